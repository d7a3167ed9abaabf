// `pasillo bag` as a real process: the four subcommands on a recording with
// their exit statuses (check 0 on a sound file and 1 on a cut one, recover then
// check 0), export's lines on stdout, and bad input (missing file, not MCAP,
// unknown topic, bad option) refused with exit 2 and one line naming the file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tests/components/bag/bag_recording.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"
#include "tests/kit/child_process.hpp"

namespace {

namespace kit = pasillo::kit;
using pasillo::mcap::Bytes;

const std::string kCli = PASILLO_CLI;

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

CliRun run_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  kit::ChildProcess child(argv);
  CliRun result;
  const std::optional<int> status = child.wait_exit(60.0);
  if (status && WIFEXITED(*status)) result.status = WEXITSTATUS(*status);
  result.out = child.stdout_text();
  result.err = child.stderr_text();
  return result;
}

std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(BagCli, SubcommandsAndExitStatuses) {
  pasillo::mcap::McapWriter writer;
  const std::string path = pasillo::mcap_test::scratch_path("cli.mcap");
  ASSERT_EQ(pasillo::bag_test::write_recording(writer, path, pasillo::mcap::Compression::kZstd, 200,
                                               64 * 1024)
                .scans,
            200u);
  const CliRun info = run_cli({"bag", "info", path, "--format", "json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("\"message_count\": 300"), std::string::npos) << info.out;
  const CliRun check = run_cli({"bag", "check", path});
  EXPECT_EQ(check.status, 0) << check.out;
  const CliRun exported = run_cli({"bag", "export", path, "--topic", "/yaw_cmd"});
  EXPECT_EQ(exported.status, 0) << exported.err;
  EXPECT_EQ(count_lines(exported.out), 100u);
  const CliRun csv = run_cli({"bag", "export", path, "--topic", "rt/scan", "--format", "csv"});
  EXPECT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(count_lines(csv.out), 201u);

  const Bytes file = pasillo::mcap_test::read_whole(path);
  const std::string cut = pasillo::mcap_test::scratch_path("cli_cut.mcap");
  pasillo::mcap_test::write_whole(cut, Bytes(file.begin(), file.begin() + 200000));
  const CliRun cut_check = run_cli({"bag", "check", cut});
  EXPECT_EQ(cut_check.status, 1);
  EXPECT_NE(cut_check.out.find(cut + ": offset "), std::string::npos) << cut_check.out;
  const std::string out = pasillo::mcap_test::scratch_path("cli_recovered.mcap");
  std::remove(out.c_str());
  const CliRun recover = run_cli({"bag", "recover", cut, "-o", out});
  EXPECT_EQ(recover.status, 0) << recover.err;
  EXPECT_NE(recover.out.find("wrote " + out), std::string::npos) << recover.out;
  EXPECT_EQ(run_cli({"bag", "check", out}).status, 0);
  const CliRun again = run_cli({"bag", "recover", cut, "-o", out});  // never overwrites
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(count_lines(again.err), 1u) << again.err;
  for (const std::string& p : {path, cut, out}) std::remove(p.c_str());
}

TEST(BagCli, BadInputOneLine) {
  const std::string missing = pasillo::mcap_test::scratch_path("nothing.mcap");
  const std::string text = pasillo::mcap_test::scratch_path("text.mcap");
  pasillo::mcap_test::write_whole(text, Bytes{'{', '}', '\n'});
  pasillo::mcap::McapWriter writer;
  const std::string good = pasillo::mcap_test::scratch_path("good.mcap");
  pasillo::bag_test::write_recording(writer, good, pasillo::mcap::Compression::kLz4, 10);
  kit::expect_refused({
      {{kCli, "bag", "info", missing}, missing + ": cannot open"},
      {{kCli, "bag", "info", text}, text + ": offset 0: not an MCAP file"},
      {{kCli, "bag", "export", missing, "--topic", "/scan"}, missing + ": cannot open"},
      {{kCli, "bag", "export", good, "--topic", "/odom"}, good + ": no topic /odom"},
      {{kCli, "bag", "export", good, "--topic", "/scan", "--format", "xml"}, "--format"},
      {{kCli, "bag", "check", missing}, missing + ": cannot open"},
      {{kCli, "bag", "recover", text}, text + ": offset 0: not an MCAP file"},
  });
  for (const std::string& p : {text, good}) std::remove(p.c_str());
}

}  // namespace
