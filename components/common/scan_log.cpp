// Recorded laser logs: format detection and one parser per format.
#include "components/common/scan_log.hpp"

#include "core/scip/angle_model.hpp"
#include "core/scip/ranges.hpp"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

namespace pasillo {
namespace logs {
namespace {

// A finite number that stays finite as a float (the scan's angles are floats): a
// finite double beyond FLT_MAX would become inf.
bool fits_float(double x) {
  return std::isfinite(x) && std::fabs(x) <= static_cast<double>(std::numeric_limits<float>::max());
}

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kDatFirstRange = 24;  // tokens before the 682 ranges
constexpr std::size_t kDatReadings = 682;   // URG-04LX steps 44..725
constexpr uint32_t kUrgFirstStep = 44;      // the .dat holds steps 44..725
constexpr uint32_t kUrgLastStep = 725;
constexpr uint32_t kDatEncodingChars = 3;  // values above 4095 mm occur

std::vector<std::string> split_ws(const std::string& line) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) tokens.emplace_back(line, i, j - i);
    i = j;
  }
  return tokens;
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    std::size_t comma = line.find(',', start);
    std::string field =
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // trim
    std::size_t b = field.find_first_not_of(" \t\r");
    std::size_t e = field.find_last_not_of(" \t\r");
    fields.push_back(b == std::string::npos ? std::string() : field.substr(b, e - b + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Parses a whole token as a double ("inf", "nan" accepted); false otherwise.
bool to_double(const std::string& token, double* value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || errno == ERANGE) return false;
  *value = v;
  return true;
}

bool to_long(const std::string& token, long* value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (end != token.c_str() + token.size() || errno == ERANGE) return false;
  *value = v;
  return true;
}

bool is_carmen_word(const std::string& token) {
  if (token.empty() || !std::isupper(static_cast<unsigned char>(token[0]))) return false;
  for (char c : token) {
    if (!std::isupper(static_cast<unsigned char>(c)) &&
        !std::isdigit(static_cast<unsigned char>(c)) && c != '_')
      return false;
  }
  return true;
}

// CARMEN's FLASER field of view guess: the SICK's 180 deg unless the beam
// count says 100 deg (401 beams at 0.25 deg).
double guess_fov_deg(std::size_t beams) {
  return beams == 401 ? 100.0 : 180.0;
}

// Angular step for BEAMS over FOV: inclusive end points for an odd count
// (181, 361, 401), half-open for an even count (180, 360), as CARMEN does.
double beam_increment_rad(std::size_t beams, double fov_rad) {
  if (beams < 2) return 0.0;
  const double intervals =
      (beams % 2 == 1) ? static_cast<double>(beams - 1) : static_cast<double>(beams);
  return fov_rad / intervals;
}

float carmen_range(double r, double max_range_m) {
  if (!std::isfinite(r) || r <= 0.0) return std::numeric_limits<float>::quiet_NaN();
  if (r >= max_range_m) return std::numeric_limits<float>::infinity();
  return static_cast<float>(r);
}

}  // namespace

const char* log_format_name(LogFormat format) {
  switch (format) {
    case LogFormat::kBreezySlamDat: return "breezyslam-dat";
    case LogFormat::kCarmen: return "carmen";
    case LogFormat::kCsv: return "csv";
  }
  return "unknown";
}

struct ScanLogReader::File {
  gzFile gz = nullptr;
  ~File() {
    if (gz != nullptr) gzclose(gz);
  }
};

ScanLogReader::ScanLogReader(std::unique_ptr<File> file, std::string path, LogFormat format,
                             LogOptions options)
    : file_(std::move(file)), path_(std::move(path)), format_(format), options_(options) {}

ScanLogReader::~ScanLogReader() = default;

bool ScanLogReader::read_line(std::string* line) {
  line->clear();
  char buffer[8192];
  for (;;) {
    if (gzgets(file_->gz, buffer, sizeof buffer) == nullptr) {
      if (line->empty()) return false;
      break;
    }
    line->append(buffer);
    if (!line->empty() && line->back() == '\n') break;
  }
  while (!line->empty() && (line->back() == '\n' || line->back() == '\r')) line->pop_back();
  ++line_number_;
  return true;
}

std::unique_ptr<ScanLogReader> ScanLogReader::open(const std::string& path,
                                                   const LogOptions& options, std::string* error) {
  auto file = std::make_unique<File>();
  file->gz = gzopen(path.c_str(), "rb");
  if (file->gz == nullptr) {
    *error = path + ": cannot open: " + std::strerror(errno != 0 ? errno : ENOENT);
    return nullptr;
  }
  std::unique_ptr<ScanLogReader> reader(
      new ScanLogReader(std::move(file), path, LogFormat::kCsv, options));
  std::string line;
  while (reader->read_line(&line)) {
    const std::vector<std::string> tokens = split_ws(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    if (is_carmen_word(tokens[0])) {
      reader->format_ = LogFormat::kCarmen;
    } else if (line.find(',') != std::string::npos) {
      reader->format_ = LogFormat::kCsv;
      if (line.compare(0, 7, "stamp_s") == 0) return reader;  // header line
    } else if (tokens.size() >= kDatFirstRange + kDatReadings) {
      reader->format_ = LogFormat::kBreezySlamDat;
    } else {
      *error = path + ":" + std::to_string(reader->line_number_) +
               ": unknown log format (expected BreezySLAM .dat, CARMEN FLASER/ROBOTLASER1 or CSV "
               "stamp_s,angle_min_rad,angle_increment_rad,r0,...)";
      return nullptr;
    }
    reader->pending_ = line;
    reader->has_pending_ = true;
    return reader;
  }
  if (gzeof(reader->file_->gz) == 0) {
    int code = 0;
    *error = path + ": read error: " + gzerror(reader->file_->gz, &code);
  } else {
    *error = path + ": no scans (empty file)";
  }
  return nullptr;
}

bool ScanLogReader::next(LoggedScan* scan, std::string* error) {
  error->clear();
  std::string line;
  for (;;) {
    if (has_pending_) {
      line = std::move(pending_);
      has_pending_ = false;
    } else if (!read_line(&line)) {
      int code = 0;
      const char* message = gzerror(file_->gz, &code);
      if (code != Z_OK && code != Z_STREAM_END) {
        *error = path_ + ":" + std::to_string(line_number_) + ": read error: " + message;
      }
      return false;
    }
    std::string reason;
    const std::size_t before = skipped_lines_;
    if (parse(line, scan, &reason)) {
      scan->line = line_number_;
      return true;
    }
    if (!reason.empty()) {
      *error = path_ + ":" + std::to_string(line_number_) + ": " + reason;
      return false;
    }
    if (skipped_lines_ == before) ++skipped_lines_;
  }
}

// Returns true with a scan; false with an empty reason for a line to skip;
// false with a reason for a malformed line.
bool ScanLogReader::parse(const std::string& line, LoggedScan* scan, std::string* reason) {
  reason->clear();
  if (format_ == LogFormat::kCsv) {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') return false;
    const std::vector<std::string> f = split_commas(line);
    if (f.size() < 4) {
      *reason = "expected stamp_s,angle_min_rad,angle_increment_rad,r0,... (got " +
                std::to_string(f.size()) + " fields)";
      return false;
    }
    double stamp = 0.0, amin = 0.0, ainc = 0.0;
    if (!to_double(f[0], &stamp) || !to_double(f[1], &amin) || !to_double(f[2], &ainc) ||
        !std::isfinite(stamp) || !fits_float(amin) || !fits_float(ainc)) {
      *reason = "stamp_s, angle_min_rad and angle_increment_rad must be finite numbers";
      return false;
    }
    if (f.size() - 3 > core::kMaxScanReadings) {
      *reason = "more than " + std::to_string(core::kMaxScanReadings) + " readings";
      return false;
    }
    scan->range_m.clear();
    for (std::size_t i = 3; i < f.size(); ++i) {
      double r = 0.0;
      if (!to_double(f[i], &r) || r < 0.0) {
        *reason = "reading " + std::to_string(i - 3) + " is not a range in metres, inf or nan: '" +
                  f[i] + "'";
        return false;
      }
      scan->range_m.push_back(static_cast<float>(r));
    }
    scan->stamp_s = stamp;
    scan->angle_min_rad = static_cast<float>(amin);
    scan->angle_increment_rad = static_cast<float>(ainc);
    scan->range_min_m = 0.0f;
    scan->range_max_m = static_cast<float>(options_.csv_max_range_m);
    return true;
  }

  const std::vector<std::string> t = split_ws(line);
  if (t.empty() || t[0][0] == '#') return false;

  if (format_ == LogFormat::kBreezySlamDat) {
    if (t.size() < kDatFirstRange + kDatReadings) {
      *reason = "expected at least " + std::to_string(kDatFirstRange + kDatReadings) +
                " fields (timestamp, 23 fields, 682 ranges in mm), got " + std::to_string(t.size());
      return false;
    }
    double stamp_us = 0.0;
    if (!to_double(t[0], &stamp_us) || !std::isfinite(stamp_us)) {
      *reason = "timestamp '" + t[0] + "' is not a number";
      return false;
    }
    scan->range_m.resize(kDatReadings);
    for (std::size_t i = 0; i < kDatReadings; ++i) {
      long mm = 0;
      if (!to_long(t[kDatFirstRange + i], &mm) || mm < 0 || mm > 262143) {
        *reason = "range " + std::to_string(i) + " '" + t[kDatFirstRange + i] +
                  "' is not an integer in mm";
        return false;
      }
      // SCIP semantics: 0 = no return, 1..19 = error code, else distance.
      scan->range_m[i] = core::scip::raw_to_metres(static_cast<uint32_t>(mm));
    }
    core::scip::ScanGeometry geometry{};
    core::scip::scan_geometry(core::scip::kUrg04lxModel, kUrgFirstStep, kUrgLastStep, 1,
                              kDatEncodingChars, &geometry);
    scan->stamp_s = stamp_us * 1e-6;
    scan->angle_min_rad = geometry.angle_min_rad;
    scan->angle_increment_rad = geometry.angle_increment_rad;
    scan->range_min_m = geometry.range_min_m;
    scan->range_max_m = geometry.range_max_m;
    return true;
  }

  // CARMEN
  if (t[0] == "FLASER") {
    long n = 0;
    if (t.size() < 2 || !to_long(t[1], &n) || n <= 0 ||
        n > static_cast<long>(core::kMaxScanReadings)) {
      *reason = "FLASER: bad beam count";
      return false;
    }
    const std::size_t beams = static_cast<std::size_t>(n);
    if (t.size() < 2 + beams + 7) {
      *reason = "FLASER: expected " + std::to_string(beams) +
                " ranges, 6 pose values and a timestamp, got " + std::to_string(t.size() - 2) +
                " fields";
      return false;
    }
    scan->range_m.resize(beams);
    for (std::size_t i = 0; i < beams; ++i) {
      double r = 0.0;
      if (!to_double(t[2 + i], &r)) {
        *reason = "FLASER: range " + std::to_string(i) + " '" + t[2 + i] + "' is not a number";
        return false;
      }
      scan->range_m[i] = carmen_range(r, options_.carmen_max_range_m);
    }
    double stamp = 0.0;
    if (!to_double(t[2 + beams + 6], &stamp)) {
      *reason = "FLASER: timestamp '" + t[2 + beams + 6] + "' is not a number";
      return false;
    }
    const double fov_deg = options_.fov_deg > 0.0 ? options_.fov_deg : guess_fov_deg(beams);
    const double fov_rad = fov_deg * kPi / 180.0;
    scan->stamp_s = stamp;
    scan->angle_min_rad = static_cast<float>(-0.5 * fov_rad);
    scan->angle_increment_rad = static_cast<float>(beam_increment_rad(beams, fov_rad));
    scan->range_min_m = 0.01f;
    scan->range_max_m = static_cast<float>(options_.carmen_max_range_m);
    return true;
  }
  if (t[0] == "ROBOTLASER1") {
    // type start fov res max_range accuracy remission_mode n r... m rem...
    // laser_pose(3) robot_pose(3) tv rv fwd side turn timestamp host ts
    double v[7] = {0};
    long n = 0;
    bool ok = t.size() > 9;
    for (int i = 0; ok && i < 7; ++i) ok = to_double(t[static_cast<std::size_t>(1 + i)], &v[i]);
    ok = ok && fits_float(v[1]) && fits_float(v[3]);  // the angles, kept as floats
    if (!ok || !to_long(t[8], &n) || n <= 0 || n > static_cast<long>(core::kMaxScanReadings)) {
      *reason =
          "ROBOTLASER1: bad header (type start_angle fov resolution max_range accuracy mode n)";
      return false;
    }
    const std::size_t beams = static_cast<std::size_t>(n);
    long remissions = 0;
    if (t.size() < 9 + beams + 1 || !to_long(t[9 + beams], &remissions) || remissions < 0) {
      *reason = "ROBOTLASER1: expected " + std::to_string(beams) + " ranges and a remission count";
      return false;
    }
    const std::size_t stamp_index = 9 + beams + 1 + static_cast<std::size_t>(remissions) + 6 + 5;
    double stamp = 0.0;
    if (t.size() <= stamp_index || !to_double(t[stamp_index], &stamp)) {
      *reason = "ROBOTLASER1: missing poses, velocities or timestamp";
      return false;
    }
    const double max_range =
        v[4] > 0.0 ? std::min(v[4], options_.carmen_max_range_m) : options_.carmen_max_range_m;
    scan->range_m.resize(beams);
    for (std::size_t i = 0; i < beams; ++i) {
      double r = 0.0;
      if (!to_double(t[9 + i], &r)) {
        *reason = "ROBOTLASER1: range " + std::to_string(i) + " '" + t[9 + i] + "' is not a number";
        return false;
      }
      scan->range_m[i] = carmen_range(r, max_range);
    }
    scan->stamp_s = stamp;
    scan->angle_min_rad = static_cast<float>(v[1]);
    scan->angle_increment_rad = static_cast<float>(v[3]);
    scan->range_min_m = 0.01f;
    scan->range_max_m = static_cast<float>(max_range);
    return true;
  }
  if (is_carmen_word(t[0])) return false;  // ODOM, PARAM, NEFF, RLASER, ...
  *reason = "not a CARMEN message: '" + t[0] + "'";
  return false;
}

}  // namespace logs
}  // namespace pasillo
