// A recording left by a writer killed with SIGKILL mid-flight (each
// compression): `bag check` finds it cut (exit 1), `bag recover` rewrites it
// into a file `bag check` finds sound, holding every scan from the first up to
// the last complete chunk, consecutive and byte-for-byte as serialised (the
// ranges compared through `bag export`), with the attachments.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include "components/cli/bag/bag.hpp"
#include "components/common/mcap/reader.hpp"
#include "tests/components/bag/bag_recording.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"
#include "tests/kit/child_process.hpp"

namespace {

namespace kit = pasillo::kit;
using pasillo::mcap::Compression;

uint64_t file_size(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<uint64_t>(st.st_size) : 0;
}

class BagKill : public ::testing::TestWithParam<const char*> {};

TEST_P(BagKill, KilledWriterRecoveredToItsCompleteChunks) {
  const std::string path = pasillo::mcap_test::scratch_path("killed.mcap");
  const std::string out = pasillo::mcap_test::scratch_path("killed.recovered.mcap");
  std::remove(out.c_str());
  {
    kit::ChildProcess writer({BAG_WRITE_UNTIL_KILLED, path, GetParam(), "7"});
    ASSERT_TRUE(kit::wait_until([&] { return file_size(path) > 3u << 20; }, 60.0))
        << writer.stderr_text();
    writer.signal(SIGKILL);
    const auto status = writer.wait_exit(10.0);
    ASSERT_TRUE(status && WIFSIGNALED(*status) && WTERMSIG(*status) == SIGKILL);
  }
  std::ostringstream check_out, err;
  EXPECT_EQ(pasillo::cli::run_bag_check(path, check_out, err), 1);
  EXPECT_NE(check_out.str().find("data section ends without Data End"), std::string::npos)
      << check_out.str();
  std::ostringstream report;
  ASSERT_EQ(pasillo::cli::run_bag_recover(path, out, report, err), 0) << err.str();
  std::ostringstream sound;
  EXPECT_EQ(pasillo::cli::run_bag_check(out, sound, err), 0) << sound.str();

  pasillo::mcap::McapReader cut;
  ASSERT_TRUE(cut.open(path));
  pasillo::mcap::McapReader recovered;
  ASSERT_TRUE(recovered.open(out));
  EXPECT_EQ(recovered.messages().size(), cut.scanned_messages().size());
  EXPECT_EQ(recovered.attachment_indexes().size(), 2u);
  // Every scan from 0, consecutive, each as serialised.
  std::ostringstream exported;
  ASSERT_EQ(pasillo::cli::run_bag_export(out, "/scan", "jsonl", exported, err), 0) << err.str();
  std::istringstream lines(exported.str());
  uint32_t next = 0;
  for (std::string line; std::getline(lines, line); ++next) {
    const auto j = nlohmann::json::parse(line);
    ASSERT_EQ(j["sequence"], next);
    const auto want = pasillo::bag_test::scan_message(next);
    const auto& ranges = j["message"]["ranges"];
    ASSERT_EQ(ranges.size(), pasillo::bag_test::kBeams);
    for (uint32_t k = 0; k < pasillo::bag_test::kBeams; k += 37) {
      const float got = ranges[k].is_string() ? (ranges[k] == "inf" ? INFINITY : NAN)
                                              : static_cast<float>(ranges[k].get<double>());
      ASSERT_TRUE((std::isnan(got) && std::isnan(want.ranges()[k])) || got == want.ranges()[k]);
    }
  }
  EXPECT_GT(next, 500u);  // > 3 MB of 4.4 kB scans, less the cut chunk
  std::printf("killed at %llu bytes: %u scans recovered\n",
              static_cast<unsigned long long>(file_size(path)), next);
  std::remove(path.c_str());
  std::remove(out.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, BagKill, ::testing::Values("none", "zstd", "lz4"));

}  // namespace
