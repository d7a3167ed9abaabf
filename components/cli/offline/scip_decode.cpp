// `pasillo scip decode`: decodes a captured SCIP 2.0 byte stream into one
// JSON object (or CSV row) per scan; rejected frames go to stderr with their
// byte offset and are counted in the exit summary.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "core/scip/parser.hpp"
#include "core/scip/ranges.hpp"
#include "core/scip/timestamp.hpp"

namespace pasillo {
namespace cli {
namespace {

namespace scip = core::scip;

/// Exit status when some frames were rejected (the rest was decoded).
constexpr int kExitBadFrames = 1;

void print_scan_json(const scip::Frame& frame, uint64_t timestamp_ms) {
  nlohmann::json ranges_mm = nlohmann::json::array();
  nlohmann::json ranges_m = nlohmann::json::array();
  for (std::size_t i = 0; i < frame.count; ++i) {
    const uint32_t raw = frame.ranges[i];
    ranges_mm.push_back(raw);
    if (scip::classify_raw(raw) == core::ReadingKind::kValid) {
      ranges_m.push_back(static_cast<double>(raw) / 1000.0);
    } else {
      ranges_m.push_back(nullptr);
    }
  }
  nlohmann::json line = {
      {"offset", frame.start_offset},
      {"command", scip::command_name(frame.command.id)},
      {"timestamp_ms", timestamp_ms},
      {"timestamp_raw", frame.timestamp_raw},
      {"first_step", frame.command.start_step},
      {"last_step", frame.command.end_step},
      {"cluster", frame.command.cluster == 0 ? 1 : frame.command.cluster},
      {"encoding_chars", frame.encoding_width},
      {"ranges_mm", std::move(ranges_mm)},
      {"ranges_m", std::move(ranges_m)},
  };
  std::printf("%s\n", line.dump().c_str());
}

void print_scan_csv(const scip::Frame& frame, uint64_t timestamp_ms) {
  std::printf("%llu,%s,%llu,%u,%u,%u,%zu", static_cast<unsigned long long>(frame.start_offset),
              scip::command_name(frame.command.id), static_cast<unsigned long long>(timestamp_ms),
              frame.command.start_step, frame.command.end_step,
              frame.command.cluster == 0 ? 1u : static_cast<unsigned>(frame.command.cluster),
              frame.count);
  for (std::size_t i = 0; i < frame.count; ++i) std::printf(",%u", frame.ranges[i]);
  std::printf("\n");
}

}  // namespace

int run_scip_decode(const ScipDecodeOptions& options) {
  std::ifstream in(options.path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "pasillo: error: %s: cannot open\n", options.path.c_str());
    return kExitBadInput;
  }
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) {
    std::fprintf(stderr, "pasillo: error: %s: read error\n", options.path.c_str());
    return kExitBadInput;
  }

  std::vector<uint32_t> storage(core::kMaxScanReadings);
  scip::ScipParser parser(storage.data(), storage.size());
  scip::TimestampUnwrapper clock;
  const bool csv = options.format == "csv";
  if (csv)
    std::printf("offset,command,timestamp_ms,first_step,last_step,cluster,count,ranges_mm...\n");

  std::size_t scans = 0;
  std::size_t other_replies = 0;
  auto handle = [&](scip::ParseEvent event) {
    if (event == scip::ParseEvent::kFrame) {
      const scip::Frame& frame = parser.frame();
      if (frame.kind != scip::FrameKind::kScan) {
        ++other_replies;
        return;
      }
      const uint64_t t = clock.unwrap(frame.timestamp_raw);
      if (csv) {
        print_scan_csv(frame, t);
      } else {
        print_scan_json(frame, t);
      }
      ++scans;
    } else if (event == scip::ParseEvent::kRejected) {
      const scip::Rejection& r = parser.rejection();
      std::fprintf(stderr, "%s: bad frame at byte %llu: %s in %s line %u (at byte %llu)\n",
                   options.path.c_str(), static_cast<unsigned long long>(r.start_offset),
                   scip::reject_reason_name(r.reason), scip::line_kind_name(r.line),
                   static_cast<unsigned>(r.line_index),
                   static_cast<unsigned long long>(r.line_offset));
    }
  };
  for (uint8_t b : bytes) handle(parser.feed(b));
  handle(parser.finish());

  const scip::ParserStats& stats = parser.stats();
  std::fprintf(stderr,
               "%s: %zu bytes, %zu scans, %zu other replies, %u bad frames (checksum %u, malformed "
               "%u, overflow %u, truncated %u, garbage %u)\n",
               options.path.c_str(), bytes.size(), scans, other_replies, stats.rejected_total(),
               stats.rejected_by(scip::RejectReason::kChecksum),
               stats.rejected_by(scip::RejectReason::kMalformed),
               stats.rejected_by(scip::RejectReason::kOverflow),
               stats.rejected_by(scip::RejectReason::kTruncated),
               stats.rejected_by(scip::RejectReason::kGarbage));
  return stats.rejected_total() == 0 ? 0 : kExitBadFrames;
}

}  // namespace cli
}  // namespace pasillo
