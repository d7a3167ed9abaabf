// `pasillo launch` as a real process over small shell programs: what it starts,
// prints, restarts and stops, and that it leaves no process or file behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "tests/kit/child_process.hpp"

namespace {

using pasillo::kit::ChildProcess;
using pasillo::kit::wait_until;

class LaunchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/pasillo-launch-test-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    const std::string command = "rm -rf -- '" + dir_ + "'";
    EXPECT_EQ(std::system(command.c_str()), 0);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  // pids of the processes the launcher reports as started, in order.
  static std::vector<pid_t> started_pids(const std::string& out) {
    std::vector<pid_t> pids;
    const std::regex re("started [a-z_0-9]+ \\(pid ([0-9]+)\\)");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator();
         ++it) {
      pids.push_back(static_cast<pid_t>(std::stol((*it)[1])));
    }
    return pids;
  }
  static bool alive(pid_t pid) { return ::kill(pid, 0) == 0; }
  static bool has(const ChildProcess& p, const std::string& text) {
    return p.stdout_text().find(text) != std::string::npos;
  }
  std::string dir_;
};

TEST_F(LaunchTest, StartsInOrderPrefixesOutputAndStopsEverythingOnSigint) {
  const std::string file = write("two.yaml", R"(
args:
  word: hello
env:
  GREETING: ${word}
processes:
  - name: first
    cmd: [sh, -c, 'echo "$GREETING from first"; sleep 0.3; touch ${run_dir}/ready; exec sleep 100']
    ready: {path: "${run_dir}/ready", timeout_s: 10}
  - name: second
    cmd: [sh, -c, 'echo second up; sleep 100 & echo "child $!"; wait']
)");
  ChildProcess launch({PASILLO_CLI, "launch", file, "--arg", "word=hola"});
  ASSERT_TRUE(wait_until([&] { return has(launch, "[second] child "); }, 20.0))
      << launch.stdout_text();
  const std::string out = launch.stdout_text();
  EXPECT_NE(out.find("[first] hola from first"), std::string::npos) << out;
  // second starts only once first made its ready file.
  EXPECT_LT(out.find("[first] hola from first"), out.find("started second")) << out;
  const std::vector<pid_t> pids = started_pids(out);
  ASSERT_EQ(pids.size(), 2u) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("\\[second\\] child ([0-9]+)")));
  const pid_t grandchild = static_cast<pid_t>(std::stol(m[1]));
  EXPECT_TRUE(alive(pids[0]) && alive(pids[1]) && alive(grandchild));

  launch.signal(SIGINT);
  const auto status = launch.wait_exit(20.0);
  ASSERT_TRUE(status.has_value()) << launch.stdout_text();
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << launch.stdout_text();
  EXPECT_FALSE(alive(pids[0]));
  EXPECT_FALSE(alive(pids[1]));
  EXPECT_FALSE(alive(grandchild)) << "a process of a launched process outlived the launch";
  // Stopped in reverse order.
  const std::string all = launch.stdout_text();
  EXPECT_LT(all.find("second was killed by signal"), all.find("first was killed by signal")) << all;
}

TEST_F(LaunchTest, RestartsACrashedProcessWithGrowingBackoffUpToItsLimit) {
  const std::string file = write("crash.yaml", R"(
processes:
  - name: steady
    cmd: [sleep, "100"]
  - name: crashy
    cmd: [sh, -c, 'echo run; exit 3']
    restart: on-failure
    max_restarts: 2
)");
  ChildProcess launch({PASILLO_CLI, "launch", file});
  ASSERT_TRUE(wait_until([&] { return has(launch, "no restarts left"); }, 20.0))
      << launch.stdout_text();
  const std::string out = launch.stdout_text();
  EXPECT_NE(out.find("crashy exited with status 3; restart 1 in 0.5 s"), std::string::npos) << out;
  EXPECT_NE(out.find("crashy exited with status 3; restart 2 in 1.0 s"), std::string::npos) << out;
  EXPECT_EQ(started_pids(out).size(), 4u) << out;  // steady + crashy three times
  EXPECT_TRUE(launch.running()) << "a process that is not required must not end the launch";
  launch.signal(SIGTERM);
  const auto status = launch.wait_exit(20.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(WEXITSTATUS(*status), 0);
}

TEST_F(LaunchTest, ARequiredProcessEndsTheLaunchWithItsStatus) {
  const std::string file = write("required.yaml", R"(
processes:
  - name: server
    cmd: [sleep, "100"]
  - name: job
    cmd: [sh, -c, 'sleep 0.2; exit 4']
    restart: never
    required: true
)");
  ChildProcess launch({PASILLO_CLI, "launch", file});
  const auto status = launch.wait_exit(20.0);
  ASSERT_TRUE(status.has_value()) << launch.stdout_text();
  EXPECT_EQ(WEXITSTATUS(*status), 4) << launch.stdout_text();
  const std::vector<pid_t> pids = started_pids(launch.stdout_text());
  ASSERT_EQ(pids.size(), 2u);
  EXPECT_FALSE(alive(pids[0]));
}

TEST_F(LaunchTest, KillsAProcessThatIgnoresSigtermAfterItsGraceTime) {
  const std::string file = write("stubborn.yaml", R"(
processes:
  - name: stubborn
    cmd: [sh, -c, 'trap "" TERM; echo up; while true; do sleep 0.05; done']
    stop_timeout_s: 0.5
)");
  ChildProcess launch({PASILLO_CLI, "launch", file});
  ASSERT_TRUE(wait_until([&] { return has(launch, "[stubborn] up"); }, 20.0));
  const pid_t pid = started_pids(launch.stdout_text()).at(0);
  launch.signal(SIGINT);
  const auto status = launch.wait_exit(20.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(WEXITSTATUS(*status), 0);
  EXPECT_NE(launch.stdout_text().find("stubborn ignored SIGTERM for 0.5"), std::string::npos)
      << launch.stdout_text();
  EXPECT_FALSE(alive(pid));
}

TEST_F(LaunchTest, RemovesTheFastDdsFilesItsProcessesLeftButNotOthersInUse) {
  const std::string mine = "fastrtps_launchtest_left_" + std::to_string(::getpid());
  const std::string held = "fastrtps_launchtest_held_" + std::to_string(::getpid());
  const std::string file = write("shm.yaml", R"(
processes:
  - name: leaker
    cmd: [sh, -c, 'touch /dev/shm/)" + mine + R"(; echo made; exec sleep 100']
)");
  ChildProcess launch({PASILLO_CLI, "launch", file});
  ASSERT_TRUE(wait_until([&] { return has(launch, "[leaker] made"); }, 20.0));
  // A file another live process (this test) holds open must survive.
  std::ofstream keep("/dev/shm/" + held);
  ASSERT_TRUE(keep.good());
  launch.signal(SIGINT);
  ASSERT_TRUE(launch.wait_exit(20.0).has_value());
  struct stat st;
  EXPECT_NE(::stat(("/dev/shm/" + mine).c_str(), &st), 0) << launch.stdout_text();
  EXPECT_EQ(::stat(("/dev/shm/" + held).c_str(), &st), 0);
  keep.close();
  ::unlink(("/dev/shm/" + held).c_str());
  ::unlink(("/dev/shm/" + mine).c_str());
}

TEST_F(LaunchTest, AProcessThatNeverGetsReadyStopsTheLaunch) {
  const std::string file = write("late.yaml", R"(
processes:
  - name: slow
    cmd: [sleep, "100"]
    ready: {path: "${run_dir}/never", timeout_s: 0.5}
  - name: next
    cmd: [sleep, "100"]
)");
  ChildProcess launch({PASILLO_CLI, "launch", file});
  const auto status = launch.wait_exit(20.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(WEXITSTATUS(*status), 1);
  EXPECT_NE(launch.stdout_text().find("slow did not create"), std::string::npos);
  EXPECT_EQ(launch.stdout_text().find("started next"), std::string::npos);
}

TEST_F(LaunchTest, BadFilesAndArgumentsGiveOneLineNamingTheFileAndLine) {
  struct Case {
    std::string text;
    std::vector<std::string> extra;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"processes:\n  - name: a\n    cmd: [sleep, '1']\n    restrat: never\n",
       {},
       ":4: unknown key 'restrat'"},
      {"processes:\n  - name: a\n    cmd: [sleep, '${nope}']\n",
       {},
       ":3: '${nope}' is not a launch argument"},
      {"processes:\n  - name: a\n    cmd: [sleep, '1']\n", {"--arg", "x=1"}, "--arg 'x': "},
      {"processes:\n  - name: a\n    cmd: []\n", {}, ":3: process 'a' needs 'cmd'"},
      {"processes:\n  - name: a\n    cmd: [x]\n  - name: a\n    cmd: [y]\n",
       {},
       ":4: duplicate process name 'a'"},
      {"processes: [\n", {}, ": not valid YAML"},
      // Found by fuzz_launch_file: control characters of the file are escaped in the error.
      {"processes:\n  - name: a\n    cmd: [x]\n    \"re\\nstart\": never\n",
       {},
       ":4: unknown key 're\\nstart'"},
      {"processes:\n  - name: \"a\\\x01\"\n",
       {},
       ": not valid YAML: unknown escape character: \\x01"},
      {"processes:\n  - name: a\n    cmd: [no-such-program-pasillo]\n",
       {},
       "cannot run 'no-such-program-pasillo'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = write("bad" + std::to_string(i) + ".yaml", cases[i].text);
    std::vector<std::string> argv = {PASILLO_CLI, "launch", file};
    argv.insert(argv.end(), cases[i].extra.begin(), cases[i].extra.end());
    ChildProcess launch(argv);
    const auto status = launch.wait_exit(20.0);
    ASSERT_TRUE(status.has_value()) << i;
    EXPECT_NE(WEXITSTATUS(*status), 0) << i;
    const std::string all = launch.stderr_text() + launch.stdout_text();
    EXPECT_NE(all.find(cases[i].expected), std::string::npos) << "case " << i << ": " << all;
    if (i + 1 < cases.size()) {
      EXPECT_EQ(WEXITSTATUS(*status), 2) << i;
      const std::string err = launch.stderr_text();
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << all;
    }
  }
}

}  // namespace
