// Reads a file `pasillo record` wrote with @mcap/core (the MCAP project's
// reference TypeScript library; McapIndexedReader: footer, summary, indexes,
// chunk CRCs; McapStreamReader: every record, CRCs) and decodes each LaserScan
// of the scan topic with a CDR reader of its own: every scan's ranges must
// equal the published ones of manifest.json. Exit 1 on any difference.
// Usage: node read_recording.mjs NPM_DIR FILE.mcap MANIFEST.json
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { createRequire } from "node:module";

const [npmDir, file, manifestPath] = process.argv.slice(2);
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
const manifest = JSON.parse(readFileSync(manifestPath, "utf8"));
let failures = 0;
function expect(ok, what) {
  if (!ok) {
    failures++;
    console.log(`FAIL ${what}`);
  }
}

// sensor_msgs/msg/LaserScan from little-endian CDR (XCDR1, encapsulation header first).
function decodeLaserScan(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  expect(bytes[0] === 0 && bytes[1] === 1, "CDR little-endian encapsulation");
  let at = 4;
  const align = (n) => { at += (n - ((at - 4) % n)) % n; };
  const u32 = () => { align(4); const v = view.getUint32(at, true); at += 4; return v; };
  const f32 = () => { align(4); const v = view.getFloat32(at, true); at += 4; return v; };
  const sec = u32();
  const nanosec = u32();
  const frameLength = u32();
  const frameId = new TextDecoder().decode(bytes.subarray(at, at + frameLength - 1));
  at += frameLength;
  const fields = [f32(), f32(), f32(), f32(), f32(), f32(), f32()];
  const ranges = Array.from({ length: u32() }, f32);
  const intensities = Array.from({ length: u32() }, f32);
  return { sec, nanosec, frameId, fields, ranges, intensities };
}

const bytes = new Uint8Array(readFileSync(file));
const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  },
  decompressHandlers,
});
expect(indexed.header.profile === "ros2", `profile ${indexed.header.profile}`);
const scanChannel = [...indexed.channelsById.values()].find((c) => c.topic === manifest.scan_topic);
expect(scanChannel !== undefined, `a ${manifest.scan_topic} channel`);
const schema = indexed.schemasById.get(scanChannel.schemaId);
expect(schema?.name === "sensor_msgs/msg/LaserScan" && schema?.encoding === "ros2msg",
  `schema ${schema?.name} ${schema?.encoding}`);
expect(new TextDecoder().decode(schema.data).includes(`${"=".repeat(80)}\nMSG: std_msgs/Header\n`),
  "LaserScan definition with its dependencies");
expect(scanChannel.messageEncoding === "cdr" && scanChannel.metadata.has("offered_qos_profiles"),
  "cdr channel with offered_qos_profiles");
let scans = 0;
let sameRanges = 0;
for await (const m of indexed.readMessages({ topics: [manifest.scan_topic], validateCrcs: true })) {
  const scan = decodeLaserScan(m.data);
  const want = manifest.scans[scans];
  if (want && scan.frameId === "las" && scan.ranges.length === want.length &&
      scan.ranges.every((r, j) => r === Math.fround(want[j]))) {
    sameRanges++;
  } else if (scans - sameRanges < 3) {
    console.log(`FAIL scan ${scans}: frame ${scan.frameId}, ${scan.ranges.length} ranges`, scan.ranges.slice(0, 3), want?.slice(0, 3));
  }
  scans++;
}
expect(scans === manifest.scans.length, `${scans} scans read, ${manifest.scans.length} published`);
expect(sameRanges === manifest.scans.length, `${sameRanges} scans with the published ranges`);
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let records = 0;
for (let r; (r = stream.nextRecord()); ) records++;
expect(stream.done(), "stream reader reached the end");
console.log(`read_recording: ${file}: ${scans} scans decoded, ${sameRanges} equal to the published ranges, ${records} records streamed, ${failures} failures`);
process.exit(failures === 0 ? 0 : 1);
