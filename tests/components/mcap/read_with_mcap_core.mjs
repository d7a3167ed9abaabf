// Reads the sample files our writer made with @mcap/core (the MCAP project's
// reference TypeScript library): McapIndexedReader (footer, summary, chunk and
// message indexes, summary and chunk CRCs) and McapStreamReader (every record in
// file order, chunk CRCs), and checks header, topics, schema names, encodings,
// statistics and every message's sequence, log time and bytes (FNV-1a 64)
// against manifest.json; then that one flipped byte is refused. Exit 1 on any
// difference. Usage: node read_with_mcap_core.mjs NPM_DIR SAMPLES_DIR
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { createRequire } from "node:module";

const [npmDir, samplesDir] = process.argv.slice(2);
const require = createRequire(resolve(npmDir, "package.json"));
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { crc32 } = require("@foxglove/crc");
const zstd = require("@foxglove/wasm-zstd");
const lz4Module = require("@foxglove/wasm-lz4");
const lz4 = lz4Module.default ?? lz4Module;
await zstd.isLoaded;
await lz4.isLoaded;
const decompressHandlers = {
  zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
  lz4: (buffer, size) => lz4(buffer, Number(size)),
};

const manifest = JSON.parse(readFileSync(`${samplesDir}/manifest.json`, "utf8"));
let failures = 0;
function expect(ok, what) {
  if (!ok) {
    failures++;
    console.log(`FAIL ${what}`);
  }
}

function fnv1a64(bytes) {
  let h = 14695981039346656037n;
  for (const b of bytes) h = ((h ^ BigInt(b)) * 1099511628211n) & 0xffffffffffffffffn;
  return h.toString(16).padStart(16, "0");
}

function compareMessages(file, how, got, want) {
  expect(got.length === want.length, `${file} ${how}: ${got.length} messages, want ${want.length}`);
  let same = 0;
  for (let i = 0; i < Math.min(got.length, want.length); i++) {
    const g = got[i];
    const w = want[i];
    if (g.topic === w.topic && g.sequence === w.sequence && g.logTime === BigInt(w.log_time) &&
        fnv1a64(g.data) === w.fnv) {
      same++;
    } else if (same + 5 > i) {
      console.log(`FAIL ${file} ${how}: message ${i} differs`, g.topic, g.sequence, g.logTime, w);
    }
  }
  expect(same === want.length, `${file} ${how}: ${same}/${want.length} messages identical`);
  return same;
}

function readable(bytes) {
  return {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
}

function streamRecords(bytes) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const records = [];
  for (let r; (r = reader.nextRecord()); ) records.push(r);
  expect(reader.done(), "stream reader reached the end");
  return records;
}

const wantByTime = [...manifest.messages].sort((a, b) =>
  BigInt(a.log_time) < BigInt(b.log_time) ? -1 : BigInt(a.log_time) > BigInt(b.log_time) ? 1 : 0);

for (const file of manifest.files) {
  const bytes = new Uint8Array(readFileSync(`${samplesDir}/${file}`));
  const compression = file.replace(/^sample_|\.mcap$/g, "").replace("none", "");

  // Indexed: footer -> summary -> chunk indexes -> message indexes -> chunks.
  const indexed = await McapIndexedReader.Initialize({ readable: readable(bytes), decompressHandlers });
  expect(indexed.header.profile === manifest.profile, `${file}: profile ${indexed.header.profile}`);
  expect(indexed.header.library === "pasillo", `${file}: library ${indexed.header.library}`);
  const topics = {};
  for (const channel of indexed.channelsById.values()) {
    const schema = indexed.schemasById.get(channel.schemaId);
    topics[channel.topic] = schema?.name;
    expect(schema?.encoding === "ros2msg", `${file}: ${channel.topic} schema encoding`);
    expect(channel.messageEncoding === "cdr", `${file}: ${channel.topic} message encoding`);
    expect(channel.metadata.has("offered_qos_profiles"), `${file}: ${channel.topic} offered QoS`);
  }
  expect(JSON.stringify(topics) === JSON.stringify(manifest.topics),
    `${file}: topics ${JSON.stringify(topics)}`);
  const scanSchema = [...indexed.schemasById.values()].find((s) => s.name === "sensor_msgs/msg/LaserScan");
  const scanText = new TextDecoder().decode(scanSchema.data);
  expect(scanText.includes(`${"=".repeat(80)}\nMSG: std_msgs/Header\n`) &&
    scanText.includes(`${"=".repeat(80)}\nMSG: builtin_interfaces/Time\n`),
    `${file}: LaserScan definition with its dependencies`);
  expect(indexed.statistics?.messageCount === BigInt(manifest.messages.length),
    `${file}: statistics message count ${indexed.statistics?.messageCount}`);
  expect(indexed.chunkIndexes.length > 1 &&
    indexed.chunkIndexes.every((c) => c.compression === compression),
    `${file}: ${indexed.chunkIndexes.length} chunks compressed "${compression}"`);
  const dataCrc = crc32(bytes.subarray(0, Number(indexed.dataEndOffset)));
  expect(indexed.dataSectionCrc === dataCrc,
    `${file}: data section CRC ${indexed.dataSectionCrc} vs computed ${dataCrc}`);
  const byTime = [];
  for await (const m of indexed.readMessages({ validateCrcs: true })) {
    byTime.push({ topic: indexed.channelsById.get(m.channelId).topic, ...m });
  }
  const indexedSame = compareMessages(file, "indexed (log-time order)", byTime, wantByTime);

  // Stream: every record in file order.
  const records = streamRecords(bytes);
  const channels = new Map();
  const inFileOrder = [];
  const kinds = {};
  for (const r of records) {
    kinds[r.type] = (kinds[r.type] ?? 0) + 1;
    if (r.type === "Channel") channels.set(r.id, r.topic);
    if (r.type === "Message") inFileOrder.push({ topic: channels.get(r.channelId), ...r });
  }
  const streamSame = compareMessages(file, "stream (file order)", inFileOrder, manifest.messages);
  for (const kind of ["Header", "Schema", "Channel", "MessageIndex", "DataEnd", "Statistics",
    "ChunkIndex", "SummaryOffset", "Footer"]) {
    expect(kinds[kind] > 0, `${file}: stream reader saw no ${kind} record`);
  }
  expect(kinds.ChunkIndex === indexed.chunkIndexes.length, `${file}: chunk index count`);

  // One flipped byte in the last message of the first chunk, then in the summary.
  const chunk = indexed.chunkIndexes[0];
  const badChunk = bytes.slice();
  badChunk[Number(chunk.chunkStartOffset + chunk.chunkLength) - 3] ^= 0x40;
  let chunkError = "";
  try {
    streamRecords(badChunk);
  } catch (e) {
    chunkError = e.message;
  }
  expect(chunkError !== "", `${file}: a flipped byte in a chunk went unnoticed`);
  const badSummary = bytes.slice();
  badSummary[Number(indexed.footer.summaryStart) + 20] ^= 0x40;
  let summaryError = "";
  try {
    await McapIndexedReader.Initialize({ readable: readable(badSummary), decompressHandlers });
  } catch (e) {
    summaryError = e.message;
  }
  expect(/summary CRC/.test(summaryError), `${file}: summary CRC not checked (${summaryError})`);
  console.log(`mcap_core: ${file}: indexed ${indexedSame}/${manifest.messages.length} and stream ` +
    `${streamSame}/${manifest.messages.length} messages identical, ${indexed.chunkIndexes.length} ` +
    `chunks "${compression || "none"}", data CRC ok; flipped chunk byte: "${chunkError}"; ` +
    `flipped summary byte: "${summaryError}"`);
}
if (failures > 0) {
  console.log(`mcap_core: ${failures} failures`);
  process.exit(1);
}
console.log("mcap_core: every file read as written");
