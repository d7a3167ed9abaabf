// The `pasillo` command line, run as a real process: SCIP decoding of a
// captured stream, the navigators over every bundled real log, bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/scip/command.hpp"
#include "core/scip/reply_encoder.hpp"

namespace {

namespace scip = pasillo::core::scip;

const std::string kShared = PASILLO_SHARED_DIR;
const std::string kPasillo = PASILLO_CLI;

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run(const std::string& args) {
  // Per process: CTest runs the test cases of this binary in parallel.
  const std::string tag = std::to_string(getpid());
  const std::string out_path = ::testing::TempDir() + "cli_out_" + tag + ".txt";
  const std::string err_path = ::testing::TempDir() + "cli_err_" + tag + ".txt";
  const std::string cmd = kPasillo + " " + args + " >" + out_path + " 2>" + err_path;
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::vector<uint8_t> scan_reply(scip::CommandId id, uint32_t stamp,
                                const std::vector<uint32_t>& v) {
  const scip::Command echo =
      scip::make_scan_command(id, 44, static_cast<uint16_t>(44 + v.size() - 1), 0, 0, 0, nullptr);
  std::vector<uint8_t> out(scip::scan_reply_size(echo, v.size()));
  std::size_t length = 0;
  EXPECT_EQ(
      scip::encode_scan_reply(echo, stamp, v.data(), v.size(), out.data(), out.size(), &length),
      pasillo::core::Status::kOk);
  out.resize(length);
  return out;
}

TEST(Cli, ScipDecodeJsonWithBadFrameOffsets) {
  std::vector<uint32_t> values(682);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<uint32_t>(500 + i);
  values[0] = 0;   // no return
  values[1] = 7;   // error code
  values[2] = 19;  // error code
  values[3] = 20;  // shortest distance
  std::vector<uint8_t> stream;
  auto append = [&](const std::vector<uint8_t>& b) {
    stream.insert(stream.end(), b.begin(), b.end());
  };
  append(scan_reply(scip::CommandId::kMs, 1000, values));
  const std::size_t garbage_at = stream.size();
  append({'x', 'y', 'z', '\n'});
  const std::size_t bad_at = stream.size();
  std::vector<uint8_t> bad = scan_reply(scip::CommandId::kMs, 1100, values);
  bad[40] = static_cast<uint8_t>(bad[40] == '0' ? '1' : '0');  // inside a data line: checksum fails
  append(bad);
  append(scan_reply(scip::CommandId::kMd, 1200, values));  // 3-character encoding
  const std::string path = ::testing::TempDir() + std::to_string(getpid()) + "capture.scip";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(stream.data()),
             static_cast<std::streamsize>(stream.size()));

  const CliRun r = run("scip decode " + path);
  EXPECT_EQ(r.status, 1) << "bad frames make the exit status 1";
  const std::vector<std::string> out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const nlohmann::json j = nlohmann::json::parse(out[k]);
    EXPECT_EQ(j["first_step"], 44);
    EXPECT_EQ(j["ranges_mm"].size(), 682u);
    EXPECT_EQ(j["ranges_mm"][0], 0);
    EXPECT_EQ(j["ranges_mm"][1], 7);
    EXPECT_TRUE(j["ranges_m"][0].is_null());
    EXPECT_TRUE(j["ranges_m"][1].is_null());
    EXPECT_TRUE(j["ranges_m"][2].is_null());
    EXPECT_DOUBLE_EQ(j["ranges_m"][3].get<double>(), 0.020);
    EXPECT_DOUBLE_EQ(j["ranges_m"][681].get<double>(), 1.181);
  }
  EXPECT_EQ(nlohmann::json::parse(out[0])["timestamp_ms"], 1000);
  EXPECT_EQ(nlohmann::json::parse(out[1])["timestamp_ms"], 1200);
  EXPECT_EQ(nlohmann::json::parse(out[1])["command"], "MD");
  EXPECT_NE(r.err.find("bad frame at byte " + std::to_string(garbage_at) + ": garbage"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("bad frame at byte " + std::to_string(bad_at) + ": checksum"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2 scans"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 bad frames"), std::string::npos) << r.err;

  const CliRun csv = run("scip decode --format csv " + path);
  const std::vector<std::string> rows = lines(csv.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].rfind("offset,command,timestamp_ms,first_step", 0), 0u);
  EXPECT_EQ(rows[1].rfind("0,MS,1000,44,725,1,682,0,7,19,20,", 0), 0u) << rows[1];
}

TEST(Cli, ScipDecodeCleanStreamExitsZero) {
  std::vector<uint32_t> values(100, 1234);
  const std::vector<uint8_t> frame = scan_reply(scip::CommandId::kMs, 5, values);
  const std::string path = ::testing::TempDir() + std::to_string(getpid()) + "clean.scip";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(frame.data()),
             static_cast<std::streamsize>(frame.size()));
  const CliRun r = run("scip decode " + path);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 1u);
  EXPECT_NE(r.err.find("0 bad frames"), std::string::npos) << r.err;
}

struct LogCase {
  const char* path;
  std::size_t scans;
};

TEST(Cli, NavOfflineEveryMethodEveryRealLog) {
  const LogCase logs[] = {{"/data/real/urg04lx-breezyslam/exp1.dat", 756},
                          {"/data/real/carmen/intel-corrected.log.gz", 910},
                          {"/data/real/carmen/aces-corrected.log.gz", 440},
                          {"/data/real/carmen/csail-corrected.log.gz", 406}};
  for (const LogCase& log : logs) {
    for (const char* method : {"axis", "potential", "nd"}) {
      const CliRun r = run(std::string("nav offline --format csv --method ") + method + " " +
                           kShared + log.path);
      ASSERT_EQ(r.status, 0) << log.path << " " << method << ": " << r.err;
      const std::vector<std::string> rows = lines(r.out);
      ASSERT_EQ(rows.size(), log.scans + 1) << log.path << " " << method;
      EXPECT_EQ(rows[0], "index,stamp_s,yaw_rad,situation,compute_us");
      for (std::size_t i = 1; i < rows.size(); ++i) {
        std::vector<std::string> f;
        std::stringstream ss(rows[i]);
        for (std::string field; std::getline(ss, field, ',');) f.push_back(field);
        ASSERT_EQ(f.size(), 5u) << rows[i];
        EXPECT_EQ(f[0], std::to_string(i - 1));
        const double yaw = std::stod(f[2]);
        EXPECT_TRUE(std::isfinite(yaw)) << log.path << " " << method << " row " << i;
        EXPECT_LE(std::fabs(yaw), 3.14159266) << rows[i];
        EXPECT_NE(f[2].find("nan"), 0u);
        EXPECT_GE(std::stod(f[4]), 0.0);
      }
      EXPECT_NE(r.err.find("non-finite 0"), std::string::npos) << r.err;
      if (std::string(method) == "axis") {
        EXPECT_EQ(r.out.find(",gap,"), std::string::npos) << "the axis baseline never picks gaps";
      }
    }
  }
}

TEST(Cli, NavOfflineSummaryIsReadable) {
  const CliRun r = run("nav offline " + kShared + "/data/real/urg04lx-breezyslam/exp1.dat");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("scans             756"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("method            nd"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("breezyslam-dat"), std::string::npos) << r.out;
}

// The free-command share (core/eval/free_command.hpp) is the same number in the
// readable summary and in the JSON object.
TEST(Cli, NavOfflineFreeCommandShareInSummaryAndJson) {
  const std::string log = kShared + "/data/real/carmen/aces-corrected.log.gz";
  const CliRun text = run("nav offline " + log);
  const CliRun json = run("nav offline --format json " + log);
  ASSERT_EQ(text.status, 0) << text.err;
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const nlohmann::json& f = j.at("free_commands");
  EXPECT_EQ(j.at("scans").get<int>(), 440);
  EXPECT_EQ(f.at("counted").get<int>() + f.at("excluded_too_close").get<int>(), 440);
  EXPECT_LE(f.at("free").get<int>(), f.at("counted").get<int>());
  EXPECT_DOUBLE_EQ(f.at("clearance_m").get<double>(), 0.3);
  char line[160];
  std::snprintf(line, sizeof line, "free commands     %.1f %% (%d of %d scans",
                100.0 * f.at("share").get<double>(), f.at("free").get<int>(),
                f.at("counted").get<int>());
  EXPECT_NE(text.out.find(line), std::string::npos) << line << "\n" << text.out;
}

TEST(Cli, BadInputIsOneLineAndExitTwo) {
  const std::string dat = kShared + "/data/real/urg04lx-breezyslam/exp1.dat";
  std::ifstream in(dat);
  std::string first;
  std::getline(in, first);
  const std::string malformed = ::testing::TempDir() + std::to_string(getpid()) + "malformed.dat";
  std::ofstream(malformed) << first << "\n" << first.substr(0, 300) << "\n";

  const struct {
    std::string args;
    std::string expect;
  } cases[] = {
      {"nav offline /nonexistent/log.dat", "/nonexistent/log.dat: cannot open"},
      {"nav offline --method banana " + dat, "--method"},
      {"nav offline --median-k 99 " + dat, "--median-k"},
      {"nav offline " + malformed, "malformed.dat:2:"},
      {"nav offline --bogus " + dat, "--bogus"},
      {"scip decode /nonexistent/capture.bin", "/nonexistent/capture.bin: cannot open"},
      {"scip decode --format xml " + dat, "--format"},
      {"", "subcommand"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    const std::vector<std::string> err = lines(r.err);
    ASSERT_EQ(err.size(), 1u) << c.args << ": " << r.err;
    EXPECT_NE(err[0].find(c.expect), std::string::npos) << c.args << ": " << err[0];
  }
}

TEST(Cli, HelpExitsZero) {
  for (const char* args : {"--help", "nav offline --help", "scip decode --help"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args;
  }
}

}  // namespace

namespace {

// Reads attribute `name` of the element with id `id` in an SVG document.
double svg_attribute(const std::string& svg, const std::string& id, const std::string& name) {
  const std::size_t at = svg.find("id=\"" + id + "\"");
  if (at == std::string::npos) return std::nan("");
  const std::size_t a = svg.find(" " + name + "=\"", at);
  if (a == std::string::npos) return std::nan("");
  return std::stod(svg.substr(a + name.size() + 3));
}

TEST(Cli, SvgPictureMatchesTheSetPoint) {
  const std::string log = kShared + "/data/real/carmen/aces-corrected.log.gz";
  const std::string svg_path = ::testing::TempDir() + std::to_string(getpid()) + "scan.svg";
  const CliRun r = run("nav offline --format csv --svg " + svg_path + " --svg-scan 151 " + log);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_GT(rows.size(), 152u);
  std::stringstream row(rows[152]);  // header + 151 rows before
  std::string index, stamp, yaw_text, situation;
  std::getline(row, index, ',');
  std::getline(row, stamp, ',');
  std::getline(row, yaw_text, ',');
  std::getline(row, situation, ',');
  ASSERT_EQ(index, "151");
  const std::string svg = slurp(svg_path);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("id=\"principal_axis\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"safety_radius\""), std::string::npos);
  if (situation == "gap") {
    EXPECT_NE(svg.find("id=\"chosen_gap\""), std::string::npos);
  }
  // The drawn arrow points where the CSV says: x forward is up, y left is left.
  const double x1 = svg_attribute(svg, "yaw_setpoint", "x1");
  const double y1 = svg_attribute(svg, "yaw_setpoint", "y1");
  const double x2 = svg_attribute(svg, "yaw_setpoint", "x2");
  const double y2 = svg_attribute(svg, "yaw_setpoint", "y2");
  const double drawn_yaw = std::atan2(x1 - x2, y1 - y2);
  EXPECT_NEAR(drawn_yaw, std::stod(yaw_text), 0.01);

  const CliRun bad = run("nav offline --svg " + svg_path + " --svg-scan 100000 " + log);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--svg-scan 100000"), std::string::npos) << bad.err;
}

}  // namespace
