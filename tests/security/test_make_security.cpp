// deploy/security/make_security.sh into fresh folders: every identity of the
// table gets an ECDSA P-256 certificate of the identity CA and permissions
// signed by the permissions CA (checked with openssl, and not by the other CA);
// who may publish and subscribe each topic, read back from the generated
// documents with fnmatch as Fast DDS matches them, is the issue's table; a
// second run changes no byte, a table edit re-signs that identity alone;
// inconsistent material and a bad table are one-line errors (exit 2) that
// change nothing; and the secure profile without $PASILLO_SECURITY_DIR stops a
// component with a one-line error naming the variable.
#include <fnmatch.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace {

namespace fs = std::filesystem;
using Snapshot = std::map<std::string, std::string>;

const std::vector<std::string> kIdentities = {"laser",   "filter", "navigator", "navigator_ground",
                                              "gateway", "sim",    "viewer",    "operator",
                                              "observer"};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class TempDir {
 public:
  TempDir() {
    std::string pattern = ::testing::TempDir() + "pasillo-sec-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (::mkdtemp(buf.data()) != nullptr) path_ = buf.data();
  }
  ~TempDir() {
    if (!path_.empty()) fs::remove_all(path_);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

struct ScriptRun {
  int status;
  std::string output;
};

// Runs make_security.sh with `args` (already quoted); its status and output.
ScriptRun make_security(const std::string& args, const std::string& log) {
  const int status =
      sectest::run_shell("'" + std::string(PASILLO_SOURCE_DIR) +
                         "/deploy/security/make_security.sh' " + args + " >'" + log + "' 2>&1");
  return {status, read_text(log)};
}

int openssl(const std::string& args) {
  return sectest::run_shell("openssl " + args + " >/dev/null 2>&1");
}

Snapshot snapshot(const std::string& dir) {
  Snapshot files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), dir).string()] = read_text(entry.path().string());
    }
  }
  return files;
}

std::set<std::string> changed(const Snapshot& a, const Snapshot& b) {
  std::set<std::string> names;
  for (const auto& [name, text] : a) {
    auto it = b.find(name);
    if (it == b.end() || it->second != text) names.insert(name);
  }
  for (const auto& [name, text] : b) {
    if (a.count(name) == 0) names.insert(name);
  }
  return names;
}

// The topic expressions of every <kind> (publish / subscribe) rule of a permissions document.
std::vector<std::string> rule_topics(const std::string& xml, const std::string& kind) {
  std::vector<std::string> topics;
  const std::string open = "<" + kind + ">", close = "</" + kind + ">";
  for (size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const size_t end = xml.find(close, at);
    const std::string rule = xml.substr(at, end - at);
    for (size_t t = rule.find("<topic>"); t != std::string::npos; t = rule.find("<topic>", t + 1)) {
      const size_t e = rule.find("</topic>", t);
      topics.push_back(rule.substr(t + 7, e - t - 7));
    }
  }
  return topics;
}

// The identities whose permissions in `dir` let them `kind` topic `topic` (fnmatch).
std::set<std::string> who_may(const std::string& dir, const std::string& kind,
                              const std::string& topic) {
  std::set<std::string> names;
  for (const std::string& id : kIdentities) {
    const std::string xml = read_text(dir + "/identities/" + id + "/permissions.xml");
    for (const std::string& expression : rule_topics(xml, kind)) {
      if (::fnmatch(expression.c_str(), topic.c_str(), 0) == 0) names.insert(id);
    }
  }
  return names;
}

TEST(MakeSecurity, IssuesEveryIdentityOfTheTableWithSignedPermissionsThatFollowIt) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string out = tmp.path() + "/material";
  const ScriptRun run = make_security("'" + out + "'", tmp.path() + "/log");
  ASSERT_EQ(run.status, 0) << run.output;

  const std::string identity_ca = out + "/ca/identity_ca.cert.pem";
  const std::string permissions_ca = out + "/ca/permissions_ca.cert.pem";
  EXPECT_EQ(openssl("smime -verify -purpose any -text -in '" + out + "/governance.p7s' -CAfile '" +
                    permissions_ca + "' -out /dev/null"),
            0);
  EXPECT_NE(openssl("smime -verify -purpose any -text -in '" + out + "/governance.p7s' -CAfile '" +
                    identity_ca + "' -out /dev/null"),
            0)
      << "the governance must be signed by the permissions CA, not the identity CA";
  struct stat st;
  ASSERT_EQ(::stat((out + "/private").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);

  std::set<std::string> issued;
  for (const auto& entry : fs::directory_iterator(out + "/identities")) {
    issued.insert(entry.path().filename().string());
  }
  EXPECT_EQ(issued, std::set<std::string>(kIdentities.begin(), kIdentities.end()));
  for (const std::string& id : kIdentities) {
    const std::string dir = out + "/identities/" + id;
    EXPECT_EQ(openssl("verify -CAfile '" + identity_ca + "' '" + dir + "/cert.pem'"), 0) << id;
    EXPECT_NE(openssl("verify -CAfile '" + permissions_ca + "' '" + dir + "/cert.pem'"), 0) << id;
    EXPECT_EQ(sectest::run_shell("openssl x509 -in '" + dir +
                                 "/cert.pem' -noout -subject -nameopt RFC2253 | grep -qx "
                                 "'subject=CN=" +
                                 id + ",O=pasillo'"),
              0)
        << id;
    EXPECT_EQ(
        sectest::run_shell("openssl pkey -in '" + dir +
                           "/key.pem' -noout -text 2>/dev/null | grep -q 'ASN1 OID: prime256v1'"),
        0)
        << id << ": not an ECDSA P-256 key";
    ASSERT_EQ(::stat((dir + "/key.pem").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u) << id;
    EXPECT_EQ(openssl("smime -verify -purpose any -text -in '" + dir +
                      "/permissions.p7s' -CAfile '" + permissions_ca + "' -out /dev/null"),
              0)
        << id;
    const std::string xml = read_text(dir + "/permissions.xml");
    EXPECT_NE(xml.find("<subject_name>CN=" + id + ",O=pasillo</subject_name>"), std::string::npos);
    EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos) << id;
    EXPECT_NE(xml.find("<min>0</min>"), std::string::npos) << id;
    EXPECT_NE(xml.find("<max>232</max>"), std::string::npos) << id;
  }

  using Names = std::set<std::string>;
  const Names readers_of_all = {"viewer", "operator", "observer"};
  auto plus = [](Names a, const Names& b) {
    a.insert(b.begin(), b.end());
    return a;
  };
  EXPECT_EQ(who_may(out, "publish", "rt/yaw_cmd"), (Names{"navigator", "navigator_ground"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/yaw_cmd"), plus(readers_of_all, {"gateway"}));
  EXPECT_EQ(who_may(out, "publish", "rt/laser_cmd"), (Names{"viewer", "operator"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/laser_cmd"), plus(readers_of_all, {"laser", "gateway"}));
  EXPECT_EQ(who_may(out, "publish", "rt/nav_select"), (Names{"viewer", "operator"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/nav_select"),
            plus(readers_of_all, {"navigator", "navigator_ground"}));
  EXPECT_EQ(who_may(out, "publish", "rt/scan"), (Names{"laser"}));
  EXPECT_EQ(who_may(out, "publish", "rt/scan_filtered"), (Names{"filter"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/scan_filtered"),
            plus(readers_of_all, {"navigator", "navigator_ground"}));
  EXPECT_EQ(who_may(out, "publish", "rt/nav_telemetry"),
            (Names{"navigator", "navigator_ground", "gateway"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/nav_telemetry"), plus(readers_of_all, {"sim"}));
  EXPECT_EQ(who_may(out, "publish", "rt/laser_state"), (Names{"laser"}));
  EXPECT_EQ(who_may(out, "publish", "rt/firmware_telemetry"), (Names{"gateway"}));
  EXPECT_EQ(who_may(out, "publish", "rt/link_status"), (Names{"gateway"}));
  EXPECT_EQ(who_may(out, "publish", "rt/sim_state"), (Names{"sim"}));
  EXPECT_EQ(who_may(out, "publish", "rt/sim_world"), (Names{"sim"}));
  // Parameters at run time: only the operator and the viewer may ask (and so set); every
  // component reads the requests and publishes its replies and change events.
  const Names components = {"laser", "filter", "navigator", "navigator_ground", "gateway", "sim"};
  EXPECT_EQ(who_may(out, "publish", "rt/param_request"), (Names{"viewer", "operator"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/param_request"), plus(readers_of_all, components));
  EXPECT_EQ(who_may(out, "publish", "rt/param_reply"), components);
  EXPECT_EQ(who_may(out, "publish", "rt/param_events"), components);
  EXPECT_EQ(who_may(out, "subscribe", "rt/param_events"), readers_of_all);
  // The laser's mount for ROS 2 tools: the laser writes it, the viewer and observer read it.
  EXPECT_EQ(who_may(out, "publish", "rt/tf_static"), (Names{"laser"}));
  EXPECT_EQ(who_may(out, "subscribe", "rt/tf_static"), readers_of_all);
  // rt/diagnostics: every identity but the read-only observer reports its health.
  Names all_but_observer(kIdentities.begin(), kIdentities.end());
  all_but_observer.erase("observer");
  EXPECT_EQ(who_may(out, "publish", "rt/diagnostics"), all_but_observer);
  EXPECT_EQ(who_may(out, "subscribe", "rt/diagnostics"), readers_of_all);
  // Fast DDS statistics (FASTDDS_STATISTICS): everyone may publish them (Fast DDS 2.9 crashes
  // when they are denied), only the observer read them; the observer publishes nothing else.
  const std::string statistics = "_fastdds_statistics_history2history_latency";
  EXPECT_EQ(who_may(out, "publish", statistics), Names(kIdentities.begin(), kIdentities.end()));
  EXPECT_EQ(who_may(out, "subscribe", statistics), (Names{"observer"}));
  EXPECT_EQ(rule_topics(read_text(out + "/identities/observer/permissions.xml"), "publish"),
            std::vector<std::string>{"_fastdds_statistics_*"});
  // Nothing else outside rt/ is granted to anyone.
  EXPECT_TRUE(who_may(out, "publish", "other/topic").empty());
  EXPECT_TRUE(who_may(out, "subscribe", "other/topic").empty());
}

TEST(MakeSecurity, SecondRunChangesNothingAndATableEditReSignsThatIdentityAlone) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string out = tmp.path() + "/material";
  ASSERT_EQ(make_security("'" + out + "'", tmp.path() + "/log").status, 0);
  const Snapshot first = snapshot(out);
  const ScriptRun again = make_security("'" + out + "'", tmp.path() + "/log");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(changed(first, snapshot(out)).empty());

  // The observer is granted rt/laser_cmd in an edited copy of the table.
  const std::string table = tmp.path() + "/permissions.table";
  std::string text =
      read_text(std::string(PASILLO_SOURCE_DIR) + "/deploy/security/permissions.table");
  const size_t at = text.find("\nobserver ");
  ASSERT_NE(at, std::string::npos);
  const size_t bar = text.find('|', at);
  text.replace(bar, text.find('|', bar + 1) - bar, "| rt/laser_cmd ");
  std::ofstream(table) << text;
  const ScriptRun edited =
      make_security("--table '" + table + "' '" + out + "'", tmp.path() + "/log");
  ASSERT_EQ(edited.status, 0) << edited.output;
  EXPECT_EQ(changed(first, snapshot(out)),
            (std::set<std::string>{"identities/observer/permissions.p7s",
                                   "identities/observer/permissions.xml"}));
  EXPECT_EQ(rule_topics(read_text(out + "/identities/observer/permissions.xml"), "publish"),
            std::vector<std::string>{"rt/laser_cmd"});
}

TEST(MakeSecurity, InconsistentMaterialAndBadTablesAreOneLineErrorsThatChangeNothing) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string out = tmp.path() + "/material";
  ASSERT_EQ(make_security("'" + out + "'", tmp.path() + "/log").status, 0);
  fs::remove(out + "/identities/laser/key.pem");
  const Snapshot before = snapshot(out);

  const ScriptRun lost_key = make_security("'" + out + "'", tmp.path() + "/log");
  EXPECT_EQ(lost_key.status, 2);
  EXPECT_EQ(std::count(lost_key.output.begin(), lost_key.output.end(), '\n'), 1) << lost_key.output;
  EXPECT_NE(lost_key.output.find("identities/laser"), std::string::npos) << lost_key.output;
  EXPECT_TRUE(changed(before, snapshot(out)).empty());

  const std::string table = tmp.path() + "/bad.table";
  std::ofstream(table) << "# comment\nlaser | rt/scan\n";
  const ScriptRun bad =
      make_security("--table '" + table + "' '" + tmp.path() + "/other'", tmp.path() + "/log");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("bad.table:2: expected 'identity | publish | subscribe'"),
            std::string::npos)
      << bad.output;

  const ScriptRun option = make_security("--frobnicate '" + out + "'", tmp.path() + "/log");
  EXPECT_EQ(option.status, 2);
  EXPECT_NE(option.output.find("unknown option --frobnicate"), std::string::npos) << option.output;
}

// Found by fuzzing the table reader (tests/security/fuzz_table.py) and reading it: a bad
// topic expression printed its error from a subshell, and the script went on to sign
// that identity's permissions without the rest of its rules (exit 0); and the topics
// were split by an unquoted expansion, so run from a folder holding rt/x the laser's
// "rt/*" became "rt/x". The table is now read and checked whole before anything is
// made, and split without pathname expansion.
TEST(MakeSecurity, ABadTopicStopsBeforeAnythingIsMadeAndStarsAreNeverExpanded) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string table = tmp.path() + "/t.table";
  std::ofstream(table) << "laser | rt/scan bad<topic | rt/laser_cmd\n";
  const ScriptRun bad =
      make_security("--table '" + table + "' '" + tmp.path() + "/bad'", tmp.path() + "/log");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.output,
            "make_security.sh: " + table + ":1: 'bad<topic' is not a topic expression\n");
  EXPECT_FALSE(fs::exists(tmp.path() + "/bad"));

  std::ofstream(table, std::ios::trunc) << "laser | rt/* _fastdds_statistics_* | -\n";
  fs::create_directories(tmp.path() + "/cwd/rt");
  std::ofstream(tmp.path() + "/cwd/rt/x") << "";
  const ScriptRun check = make_security("--table '" + table + "' --check", tmp.path() + "/log");
  EXPECT_EQ(check.status, 0);
  EXPECT_EQ(check.output, "laser|rt/* _fastdds_statistics_*|\n");
  const int status =
      sectest::run_shell("cd '" + tmp.path() + "/cwd' && '" + std::string(PASILLO_SOURCE_DIR) +
                         "/deploy/security/make_security.sh' --table '" + table + "' '" +
                         tmp.path() + "/out' >/dev/null 2>&1");
  ASSERT_EQ(status, 0);
  const std::string xml = read_text(tmp.path() + "/out/identities/laser/permissions.xml");
  EXPECT_EQ(rule_topics(xml, "publish"),
            (std::vector<std::string>{"rt/*", "_fastdds_statistics_*"}));
  EXPECT_TRUE(rule_topics(xml, "subscribe").empty());
}

TEST(MakeSecurity, SecureProfileWithoutItsMaterialIsAOneLineErrorNamingWhatIsMissing) {
  ::unsetenv("PASILLO_SECURITY_DIR");
  const std::vector<std::string> env = {
      "PASILLO_DDS_PROFILE=secure",
      "PASILLO_PROFILES_DIR=" + std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles",
      "ROS_DOMAIN_ID=" + std::to_string(kit::fresh_domain_id())};
  kit::ChildProcess filter({PASILLO_FILTER}, env);
  const auto status = filter.wait_exit(20.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2) << filter.stderr_text();
  const std::string err = filter.stderr_text();
  EXPECT_EQ(err.rfind("pasillo-filter: ", 0), 0u) << err;
  EXPECT_NE(err.find("$PASILLO_SECURITY_DIR"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

// Fast DDS 2.9 crashes creating a secure participant whose statistics writers
// ($FASTDDS_STATISTICS) are denied; the table grants them, so a component runs.
TEST(MakeSecurity, SecureComponentWithFastDdsStatisticsRunsAndStopsCleanly) {
  sectest::Material material;
  ASSERT_NO_THROW(material = sectest::material());
  const std::vector<std::string> env = {
      "PASILLO_DDS_PROFILE=secure", "PASILLO_SECURITY_DIR=" + material.genuine,
      "PASILLO_PROFILES_DIR=" + std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles",
      "ROS_DOMAIN_ID=" + std::to_string(kit::fresh_domain_id()),
      "FASTDDS_STATISTICS=HISTORY_LATENCY_TOPIC;PUBLICATION_THROUGHPUT_TOPIC"};
  kit::ChildProcess filter({PASILLO_FILTER}, env);
  EXPECT_FALSE(filter.wait_exit(3.0).has_value()) << filter.stderr_text();
  EXPECT_EQ(filter.terminate(10.0), std::optional<int>(0)) << filter.stderr_text();
}

// --revoke: the certificate goes into the identity CA's revocation list and the
// identity is issued anew; a participant holding the old key, certificate and
// permissions (a copy taken before, with the old list) is never matched by one
// that has the new list, while the reissued identity is.
TEST(MakeSecurity, RevokedIdentityIsRefusedByParticipantsWithTheNewRevocationList) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string out = tmp.path() + "/material";
  const std::string stolen = tmp.path() + "/stolen";
  ASSERT_EQ(make_security("'" + out + "'", tmp.path() + "/log").status, 0);
  fs::copy(out, stolen, fs::copy_options::recursive);
  const ScriptRun revoke = make_security("--revoke operator '" + out + "'", tmp.path() + "/log");
  ASSERT_EQ(revoke.status, 0) << revoke.output;
  EXPECT_NE(revoke.output.find("revoked identity operator"), std::string::npos) << revoke.output;
  const std::string crl_check = "verify -crl_check -CRLfile '" + out +
                                "/ca/identity_ca.crl.pem' -CAfile '" + out +
                                "/ca/identity_ca.cert.pem' ";
  EXPECT_NE(openssl(crl_check + "'" + stolen + "/identities/operator/cert.pem'"), 0);
  EXPECT_EQ(openssl(crl_check + "'" + out + "/identities/operator/cert.pem'"), 0);
  EXPECT_EQ(openssl(crl_check + "'" + out + "/identities/viewer/cert.pem'"), 0);
  const Snapshot after = snapshot(out);
  ASSERT_EQ(make_security("'" + out + "'", tmp.path() + "/log").status, 0);
  EXPECT_TRUE(changed(after, snapshot(out)).empty());

  const int domain = kit::fresh_domain_id();
  sectest::TestParticipant gateway(domain, "gateway", out);
  auto commands = gateway.sample<pasillo::msg::LaserCommandPubSubType>("rt/laser_cmd", "command");
  sectest::TestParticipant thief(domain, "operator", stolen);
  auto* stolen_writer =
      thief.writer<pasillo::msg::LaserCommandPubSubType>("rt/laser_cmd", "command");
  sectest::TestParticipant reissued(domain, "operator", out);
  auto* writer = reissued.writer<pasillo::msg::LaserCommandPubSubType>("rt/laser_cmd", "command");
  ASSERT_TRUE(kit::wait_until([&] { return writer->matched() >= 1; }, 30.0));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  EXPECT_EQ(stolen_writer->matched(), 0);
  EXPECT_EQ(commands->matched(), 1);
}

}  // namespace
}  // namespace pasillo
