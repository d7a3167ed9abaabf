// UrgResponder: SCIP 2.0 replies with the core encoders.
#include "sim/urg_responder.hpp"

#include "core/scip/reply_encoder.hpp"

namespace pasillo {
namespace sim {

namespace scip = core::scip;

void UrgResponder::receive(const uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n' || c == '\r') {
      if (!line_.empty()) answer(line_);
      line_.clear();
    } else if (line_.size() < 256) {
      line_.push_back(c);
    }
  }
}

void UrgResponder::put(const uint8_t* data, size_t n) {
  out_.insert(out_.end(), data, data + n);
}

void UrgResponder::answer(const std::string& line) {
  ++commands_;
  scip::Command c{};
  uint8_t out[1024];
  size_t n = 0;
  if (scip::parse_command(reinterpret_cast<const uint8_t*>(line.data()), line.size(), &c) !=
      core::Status::kOk) {
    ++bad_commands_;  // not answered: the session's reply timeout handles it
    return;
  }
  switch (c.id) {
    case scip::CommandId::kQt:
    case scip::CommandId::kRs:
      streaming_ = false;
      scip::encode_status_reply(c, '0', '0', out, sizeof(out), &n);
      break;
    case scip::CommandId::kScip20:
      scip::encode_status_reply(c, '0', 'E', out, sizeof(out), &n);
      break;
    case scip::CommandId::kSs:
    case scip::CommandId::kBm: scip::encode_status_reply(c, '0', '0', out, sizeof(out), &n); break;
    case scip::CommandId::kVv: {
      const char* lines[] = {"VEND:Hokuyo Automatic Co.,Ltd.", "PROD:SOKUIKI Sensor URG-04LX",
                             "FIRM:3.3.00", "PROT:SCIP 2.0", "SERI:H0000000 (simulated)"};
      scip::encode_param_reply(c, lines, 5, out, sizeof(out), &n);
      break;
    }
    case scip::CommandId::kPp: {
      const char* lines[] = {"MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.)",
                             "DMIN:20",
                             "DMAX:5600",
                             "ARES:1024",
                             "AMIN:44",
                             "AMAX:725",
                             "AFRT:384",
                             "SCAN:600"};
      scip::encode_param_reply(c, lines, 8, out, sizeof(out), &n);
      break;
    }
    case scip::CommandId::kMs:
    case scip::CommandId::kMd:
      stream_ = c;
      streaming_ = true;
      scip::encode_status_reply(c, '0', '0', out, sizeof(out), &n);
      break;
    default:
      // II, GS, GD: not used by the firmware's session; answered as not supported.
      scip::encode_status_reply(c, '0', 'E', out, sizeof(out), &n);
      break;
  }
  put(out, n);
}

bool UrgResponder::put_scan(const std::vector<uint32_t>& values, uint32_t timestamp_ms) {
  if (!streaming_ || stream_.end_step < stream_.start_step) return false;
  const size_t cluster = stream_.cluster == 0 ? 1u : stream_.cluster;
  const size_t steps = static_cast<size_t>(stream_.end_step - stream_.start_step) + 1u;
  if (values.size() != (steps + cluster - 1u) / cluster) return false;
  std::vector<uint8_t> out(scip::scan_reply_size(stream_, values.size()) + 16u);
  size_t n = 0;
  if (scip::encode_scan_reply(stream_, timestamp_ms & 0xFFFFFFu, values.data(), values.size(),
                              out.data(), out.size(), &n) != core::Status::kOk) {
    return false;
  }
  put(out.data(), n);
  return true;
}

size_t UrgResponder::read(uint8_t* out, size_t capacity) {
  size_t n = 0;
  while (n < capacity && !out_.empty()) {
    out[n++] = out_.front();
    out_.pop_front();
  }
  return n;
}

}  // namespace sim
}  // namespace pasillo
