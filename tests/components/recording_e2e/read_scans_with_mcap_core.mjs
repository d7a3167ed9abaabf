// Reads a recording with @mcap/core (the MCAP project's TypeScript library:
// McapIndexedReader through the summary and chunk indexes, CRCs validated, and
// McapStreamReader over every record), decodes each /scan LaserScan with a CDR
// reader of its own and compares its ranges with the scans the test received
// live (manifest: stamp "sec.nanosec" -> ranges). Prints one line of counts;
// exit 1 when a scan differs, a stamp is unknown or a reader fails.
// Usage: node read_scans_with_mcap_core.mjs NPM_DIR FILE.mcap MANIFEST.json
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

// sensor_msgs/msg/LaserScan from little-endian CDR (XCDR1, encapsulation header first).
function decodeLaserScan(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes[0] !== 0 || bytes[1] !== 1) throw new Error("not little-endian CDR");
  let at = 4;
  const align = (n) => { at += (n - ((at - 4) % n)) % n; };
  const u32 = () => { align(4); const v = view.getUint32(at, true); at += 4; return v; };
  const f32 = () => { align(4); const v = view.getFloat32(at, true); at += 4; return v; };
  const sec = u32();
  const nanosec = u32();
  const frameLength = u32();
  at += frameLength;
  for (let i = 0; i < 7; i++) f32();  // angle_min .. range_max
  const ranges = Array.from({ length: u32() }, f32);
  return { stamp: `${sec}.${nanosec}`, ranges };
}

const same = (a, b) => a === b || (Number.isNaN(a) && Number.isNaN(b));
const bytes = new Uint8Array(readFileSync(file));
const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  },
  decompressHandlers,
});
let scans = 0, equal = 0, differ = 0, unknown = 0;
for await (const m of indexed.readMessages({ topics: ["/scan"], validateCrcs: true })) {
  scans++;
  const scan = decodeLaserScan(m.data);
  const want = manifest[scan.stamp];
  if (want === undefined) {
    unknown++;
  } else if (want.length === scan.ranges.length &&
             scan.ranges.every((r, j) => same(r, want[j] === null ? NaN : Math.fround(want[j])))) {
    equal++;
  } else {
    if (differ++ < 3) console.log(`differs: scan ${scan.stamp}`, scan.ranges.slice(0, 3), want.slice(0, 3));
  }
}
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let records = 0, attachments = 0;
for (let r; (r = stream.nextRecord()); ) {
  records++;
  if (r.type === "Attachment") attachments++;
}
const done = stream.done();
console.log(`mcap_core ${file}: scans ${scans} equal ${equal} differ ${differ} unknown ${unknown} ` +
            `records ${records} attachments ${attachments} stream_done ${done}`);
process.exit(differ === 0 && unknown === 0 && done ? 0 : 1);
