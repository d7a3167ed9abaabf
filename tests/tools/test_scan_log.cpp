// Recorded-log reader: the bundled real logs and malformed input.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "components/common/scan_log.hpp"

namespace {

using pasillo::logs::LogFormat;
using pasillo::logs::LoggedScan;
using pasillo::logs::LogOptions;
using pasillo::logs::ScanLogReader;

const std::string kShared = PASILLO_SHARED_DIR;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct LogStats {
  std::size_t scans = 0;
  std::size_t readings = 0;
  std::size_t no_return = 0;
  std::size_t errors = 0;
  LoggedScan first;
};

LogStats read_all(const std::string& path, LogFormat expected, LogOptions options = {}) {
  std::string error;
  auto reader = ScanLogReader::open(path, options, &error);
  EXPECT_TRUE(reader) << error;
  LogStats stats;
  if (!reader) return stats;
  EXPECT_EQ(reader->format(), expected);
  LoggedScan scan;
  while (reader->next(&scan, &error)) {
    if (stats.scans == 0) stats.first = scan;
    ++stats.scans;
    for (float r : scan.range_m) {
      ++stats.readings;
      if (std::isinf(r)) ++stats.no_return;
      if (std::isnan(r)) ++stats.errors;
      if (std::isfinite(r)) {
        EXPECT_GE(r, 0.0f);
      }
    }
  }
  EXPECT_EQ(error, "") << path;
  return stats;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string open_error(const std::string& path) {
  std::string error;
  auto reader = ScanLogReader::open(path, LogOptions{}, &error);
  if (!reader) return error;
  LoggedScan scan;
  while (reader->next(&scan, &error)) {
  }
  return error;
}

TEST(ScanLog, BreezySlamDatRealLog) {
  const LogStats s =
      read_all(kShared + "/data/real/urg04lx-breezyslam/exp1.dat", LogFormat::kBreezySlamDat);
  EXPECT_EQ(s.scans, 756u);
  EXPECT_EQ(s.readings, 756u * 682u);
  ASSERT_EQ(s.first.range_m.size(), 682u);
  EXPECT_NEAR(s.first.angle_min_rad / kDeg, -119.53, 0.01);
  EXPECT_NEAR((s.first.angle_min_rad + 681 * s.first.angle_increment_rad) / kDeg, 119.88, 0.01);
  EXPECT_NEAR(s.first.stamp_s, 212.387282, 1e-6);
  // The data README says 55-58 % of values are 0 (no return) or error codes.
  const double invalid =
      static_cast<double>(s.no_return + s.errors) / static_cast<double>(s.readings);
  EXPECT_GT(invalid, 0.50);
  EXPECT_LT(invalid, 0.62);
  EXPECT_GT(s.errors, 0u);  // codes 1..19 occur (e.g. the 1s and 7s of scan 0)
  // Scan 0: readings 58..61 are '1' (an error code, NaN), never 1 mm; 0 is no return.
  for (std::size_t i = 58; i <= 61; ++i) EXPECT_TRUE(std::isnan(s.first.range_m[i])) << i;
  EXPECT_TRUE(std::isinf(s.first.range_m[0]));
}

TEST(ScanLog, CarmenLogsGzip) {
  struct Case {
    const char* file;
    std::size_t scans;
    std::size_t beams;
    double increment_deg;
  } cases[] = {{"intel", 910, 180, 1.0}, {"aces", 440, 180, 1.0}, {"csail", 406, 361, 0.5}};
  for (const Case& c : cases) {
    const LogStats s =
        read_all(kShared + "/data/real/carmen/" + c.file + "-corrected.log.gz", LogFormat::kCarmen);
    EXPECT_EQ(s.scans, c.scans) << c.file;
    ASSERT_EQ(s.first.range_m.size(), c.beams) << c.file;
    EXPECT_NEAR(s.first.angle_min_rad / kDeg, -90.0, 1e-4) << c.file;
    EXPECT_NEAR(s.first.angle_increment_rad / kDeg, c.increment_deg, 1e-5) << c.file;
    EXPECT_GT(s.no_return, 0u) << c.file << ": maximum-range readings become +inf";
  }
}

TEST(ScanLog, CarmenFovOverride) {
  LogOptions options;
  options.fov_deg = 90.0;
  const LogStats s =
      read_all(kShared + "/data/real/carmen/aces-corrected.log.gz", LogFormat::kCarmen, options);
  EXPECT_NEAR(s.first.angle_min_rad / kDeg, -45.0, 1e-4);
  EXPECT_NEAR(s.first.angle_increment_rad / kDeg, 0.5, 1e-5);
}

TEST(ScanLog, PlainAndGzipReadTheSame) {
  const std::string gz = kShared + "/data/real/carmen/aces-corrected.log.gz";
  const std::string plain = ::testing::TempDir() + "aces-plain.log";
  {
    gzFile in = gzopen(gz.c_str(), "rb");
    ASSERT_NE(in, nullptr);
    std::ofstream out(plain, std::ios::binary);
    char buf[65536];
    int n = 0;
    while ((n = gzread(in, buf, sizeof buf)) > 0) out.write(buf, n);
    gzclose(in);
  }
  const LogStats a = read_all(gz, LogFormat::kCarmen);
  const LogStats b = read_all(plain, LogFormat::kCarmen);
  EXPECT_EQ(a.scans, b.scans);
  EXPECT_EQ(a.no_return, b.no_return);
  std::remove(plain.c_str());
}

TEST(ScanLog, CsvWithHeaderAndSpecialValues) {
  const std::string path = write_temp("ok.csv",
                                      "stamp_s,angle_min_rad,angle_increment_rad,r0,r1,r2\n0.1,-0."
                                      "5,0.5,1.0,inf,nan\n0.2,-0.5,0.5,2,3,4\n");
  const LogStats s = read_all(path, LogFormat::kCsv);
  EXPECT_EQ(s.scans, 2u);
  EXPECT_EQ(s.no_return, 1u);
  EXPECT_EQ(s.errors, 1u);
  EXPECT_FLOAT_EQ(s.first.angle_min_rad, -0.5f);
  std::remove(path.c_str());
}

TEST(ScanLog, BadInputNamesFileAndLine) {
  EXPECT_EQ(open_error("/nonexistent/x.log").rfind("/nonexistent/x.log: cannot open", 0), 0u);

  const std::string unknown = write_temp("unknown.txt", "hello world\n");
  EXPECT_NE(open_error(unknown).find("unknown.txt:1: unknown log format"), std::string::npos);

  const std::string empty = write_temp("empty.txt", "");
  EXPECT_NE(open_error(empty).find("no scans"), std::string::npos);

  const std::string csv = write_temp("bad.csv", "0.1,-0.5,0.5,1.0\n0.2,-0.5,0.5,abc\n");
  EXPECT_NE(open_error(csv).find("bad.csv:2: reading 0"), std::string::npos) << open_error(csv);

  // fuzz_scan_log's finding (22 Dec 2026): a finite angle beyond a float's range became
  // an infinite angle_min_rad; it is now the finite-number error.
  const std::string huge = write_temp("huge.csv", "0.1,1e300,0.5,1.0\n");
  EXPECT_NE(open_error(huge).find("huge.csv:1: stamp_s, angle_min_rad and angle_increment_rad "
                                  "must be finite numbers"),
            std::string::npos)
      << open_error(huge);

  const std::string flaser = write_temp("bad.log", "ODOM 0 0 0 0 0 0 0 h 0\nFLASER 3 1.0 2.0\n");
  EXPECT_NE(open_error(flaser).find("bad.log:2: FLASER"), std::string::npos) << open_error(flaser);

  // A .dat line cut short after the first good line.
  std::ifstream in(kShared + "/data/real/urg04lx-breezyslam/exp1.dat");
  std::string line1, line2;
  std::getline(in, line1);
  std::getline(in, line2);
  const std::string dat =
      write_temp("cut.dat", line1 + "\n" + line2.substr(0, line2.size() / 2) + "\n");
  EXPECT_NE(open_error(dat).find("cut.dat:2: expected at least 706 fields"), std::string::npos)
      << open_error(dat);

  const std::string negative = write_temp(
      "neg.dat", line1 + "\n" + [&] {
        std::string l = line2;
        const std::size_t pos = l.find(" 2229 ");
        return pos == std::string::npos ? l : l.replace(pos, 6, " -5 ");
      }());
  const std::string err = open_error(negative);
  if (line2.find(" 2229 ") != std::string::npos) {
    EXPECT_NE(err.find("neg.dat:2: range"), std::string::npos) << err;
  }
}

}  // namespace
