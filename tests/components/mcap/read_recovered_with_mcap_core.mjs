// Reads the files mcap::recover() made from cut recordings (mcap_write_recovered)
// with @mcap/core: McapIndexedReader (footer, summary, indexes, CRCs; its
// messages in log-time order, its attachments and metadata) and
// McapStreamReader (every record, CRCs validated); each file must hold exactly
// the messages recovered.json lists (topic, sequence, log time, FNV-1a 64 of
// the bytes), with its statistics, and the attachment's bytes. Exit 1 on any
// difference. Usage: node read_recovered_with_mcap_core.mjs NPM_DIR DIR
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { createRequire } from "node:module";

const [npmDir, dir] = process.argv.slice(2);
const require = createRequire(resolve(npmDir, "package.json"));
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const zstd = require("@foxglove/wasm-zstd");
const lz4Module = require("@foxglove/wasm-lz4");
const lz4 = lz4Module.default ?? lz4Module;
await zstd.isLoaded;
await lz4.isLoaded;
const decompressHandlers = {
  zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
  lz4: (buffer, size) => lz4(buffer, Number(size)),
};

const manifest = JSON.parse(readFileSync(`${dir}/recovered.json`, "utf8"));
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
const key = (m) => `${m.topic} ${m.sequence} ${m.log_time ?? m.logTime} ${m.fnv}`;

let messagesSeen = 0;
for (const entry of manifest.files) {
  const bytes = new Uint8Array(readFileSync(`${dir}/${entry.file}`));
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const file = entry.file;
  let indexed;
  try {
    indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  } catch (e) {
    expect(false, `${file}: McapIndexedReader refused it: ${e.message}`);
    continue;
  }
  const want = entry.messages.map(key).sort();
  const got = [];
  for await (const m of indexed.readMessages({ validateCrcs: true })) {
    got.push(key({ topic: indexed.channelsById.get(m.channelId).topic, sequence: m.sequence,
      logTime: m.logTime, fnv: fnv1a64(m.data) }));
  }
  got.sort();
  expect(JSON.stringify(got) === JSON.stringify(want),
    `${file}: indexed reader: ${got.length} messages, want ${want.length} (or they differ)`);
  expect(indexed.statistics?.messageCount === BigInt(want.length), `${file}: statistics count`);
  expect(indexed.chunkIndexes.every((c) => c.compression === entry.compression),
    `${file}: chunk compression`);
  expect(indexed.attachmentIndexes.length === entry.attachments, `${file}: attachment indexes`);
  expect(indexed.metadataIndexes.length === entry.metadata, `${file}: metadata indexes`);
  for await (const a of indexed.readAttachments()) {
    expect(a.name === "config/navigator.yaml" && a.mediaType === "application/yaml" &&
      new TextDecoder().decode(a.data) === manifest.config, `${file}: attachment ${a.name}`);
  }
  for await (const m of indexed.readMetadata()) {
    expect(m.name === "pasillo" && m.metadata.get("version") === "0.14", `${file}: metadata`);
  }
  // Stream: every record in file order, CRCs validated.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let streamed = 0;
  const kinds = {};
  try {
    for (let r; (r = stream.nextRecord()); ) {
      kinds[r.type] = (kinds[r.type] ?? 0) + 1;
      if (r.type === "Message") streamed++;
    }
    expect(stream.done(), `${file}: stream reader did not reach the end`);
  } catch (e) {
    expect(false, `${file}: McapStreamReader: ${e.message}`);
  }
  expect(streamed === want.length, `${file}: stream reader ${streamed} messages`);
  expect((kinds.Attachment ?? 0) === entry.attachments, `${file}: stream attachments`);
  expect(kinds.Footer === 1 && kinds.DataEnd === 1, `${file}: Data End and Footer`);
  messagesSeen += got.length;
}
console.log(`mcap_core: ${manifest.files.length} recovered files, ${messagesSeen} messages ` +
  `read by McapIndexedReader and McapStreamReader (CRCs validated)`);
if (failures > 0) {
  console.log(`mcap_core: ${failures} failures`);
  process.exit(1);
}
