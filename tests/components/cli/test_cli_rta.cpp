// `pasillo rta` as a real process: the thesis's table in the three formats with exit 0, a
// missing deadline with exit 1, and bad tables with a one-line error naming file:line, exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tests/kit/child_process.hpp"

namespace {

namespace kit = pasillo::kit;

const std::string kCli = PASILLO_CLI;
const std::string kThesisTable = std::string(PASILLO_SOURCE_DIR) + "/docs/rta/thesis_tasks.csv";
constexpr double kProcessTimeoutS = 60.0;

struct CliRun {
  int status = -1;  // exit code, -1 when it did not exit normally in time
  std::string out;
  std::string err;
};

CliRun run_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  kit::ChildProcess child(argv);
  CliRun result;
  const std::optional<int> status = child.wait_exit(kProcessTimeoutS);
  if (status && WIFEXITED(*status)) result.status = WEXITSTATUS(*status);
  result.out = child.stdout_text();
  result.err = child.stderr_text();
  return result;
}

std::string write_table(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/pasillo_rta_" + name + ".csv";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::size_t count_lines(const std::string& text) {
  std::size_t lines = 0;
  for (char ch : text) lines += ch == '\n' ? 1u : 0u;
  return lines;
}

TEST(CliRta, ThesisTableJson) {
  const CliRun run = run_cli({"rta", kThesisTable, "--format", "json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_TRUE(out["all_meet"].get<bool>());
  EXPECT_NEAR(out["utilisation"].get<double>(), 0.549683, 1e-6);
  const std::vector<std::string> names = {"Laser", "Decode", "Navigation", "XBee"};
  const std::vector<double> work = {7.369, 36.369, 68.369, 207.0};
  const std::vector<double> response = {7.369, 36.369, 68.369, 71.0};
  ASSERT_EQ(out["tasks"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const nlohmann::json& task = out["tasks"][i];
    EXPECT_EQ(task["name"], names[i]);
    EXPECT_DOUBLE_EQ(task["W_ms"].get<double>(), work[i]);
    EXPECT_TRUE(task["W_meets"].get<bool>());
    EXPECT_DOUBLE_EQ(task["R_ms"].get<double>(), response[i]);
    EXPECT_TRUE(task["R_meets"].get<bool>());
  }
}

TEST(CliRta, ThesisTableCsvAndText) {
  const CliRun csv = run_cli({"rta", kThesisTable, "--format", "csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out,
            "name,priority,C_ms,T_ms,D_ms,B_ms,W_ms,W_meets,R_ms,R_meets,iterations\n"
            "Laser,4,7,126,126,0.369,7.369,1,7.369,1,1\n"
            "Decode,3,29,126,126,0.369,36.369,1,36.369,1,1\n"
            "Navigation,2,32,126,126,0.369,68.369,1,68.369,1,1\n"
            "XBee,1,3,300,300,0,207,1,71,1,1\n");
  const CliRun text = run_cli({"rta", kThesisTable});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("U = sum C/T = 54.968 %"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("68.369"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("all tasks meet their deadlines"), std::string::npos) << text.out;
}

TEST(CliRta, MissExitsOne) {
  const std::string path = write_table("miss",
                                       "name,priority,C_ms,T_ms,D_ms,B_ms\n"
                                       "fast,2,2,3,3,0\n"
                                       "slow,1,2,5,5,0\n");
  const CliRun run = run_cli({"rta", path, "--format", "csv"});
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.out.find("slow,1,2,5,5,0,6,0,miss,0,"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("fast,2,2,3,3,0,2,1,2,1,1"), std::string::npos) << run.out;
}

struct BadCase {
  const char* name;
  const char* text;
  const char* says;  // expected stderr after "pasillo rta: FILE"
};

void PrintTo(const BadCase& bad, std::ostream* os) {
  *os << bad.name;
}

class CliRtaBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliRtaBad, OneLineErrorExitTwo) {
  const std::string path = write_table(GetParam().name, GetParam().text);
  const CliRun run = run_cli({"rta", path});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(count_lines(run.err), 1u) << run.err;
  EXPECT_EQ(run.err, "pasillo rta: " + path + GetParam().says + "\n");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliRtaBad,
    ::testing::Values(
        BadCase{"missing_column", "name,priority,C_ms,T_ms,B_ms\na,1,1,2,0\n",
                ":1: header: missing column 'D_ms' (expected name,priority,C_ms,T_ms,D_ms,B_ms)"},
        BadCase{"not_a_number", "name,priority,C_ms,T_ms,D_ms,B_ms\na,1,1,2,2,0\nb,2,1,abc,2,0\n",
                ":3: T_ms 'abc' is not a number"},
        BadCase{"negative", "name,priority,C_ms,T_ms,D_ms,B_ms\na,1,-3,10,10,0\n",
                ":2: C_ms '-3' is negative"},
        BadCase{"duplicate", "name,priority,C_ms,T_ms,D_ms,B_ms\nx,1,1,4,4,0\nx,2,1,4,4,0\n",
                ":3: duplicate task name 'x'"},
        BadCase{"deadline_beyond_period", "name,priority,C_ms,T_ms,D_ms,B_ms\na,1,1,4,5,0\n",
                ":2: D_ms 5 > T_ms 4 (the analysis assumes D <= T)"},
        BadCase{"empty", "# header only\nname,priority,C_ms,T_ms,D_ms,B_ms\n",
                ":2: empty table: no task after the header"}),
    [](const ::testing::TestParamInfo<BadCase>& case_info) {
      return std::string(case_info.param.name);
    });

TEST(CliRta, MissingFileAndBadFormat) {
  const CliRun missing = run_cli({"rta", "/nonexistent/tasks.csv"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "pasillo rta: /nonexistent/tasks.csv: cannot open the file\n");
  const CliRun format = run_cli({"rta", kThesisTable, "--format", "xml"});
  EXPECT_EQ(format.status, 2);
  EXPECT_EQ(count_lines(format.err), 1u) << format.err;
  EXPECT_NE(format.err.find("--format"), std::string::npos) << format.err;
}

}  // namespace
