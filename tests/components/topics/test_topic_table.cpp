// The topic table against what it names: every QoS profile is a data_writer and a
// data_reader profile of deploy/profiles/qos.xml and makes a real writer and reader on a
// fresh loopback domain (which then match), every type name is the generated type's, and
// the "Topics" table of docs/COMPONENTS.md is the table, row for row, and every other
// table row in docs/ that names topics with a type and profile agrees with it.
#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

std::string read_text(const std::string& relative) {
  std::ifstream in(kit::source_path(relative));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The profile names of one element kind ("data_writer") in qos.xml.
std::set<std::string> profiles(const std::string& xml, const std::string& kind) {
  std::set<std::string> names;
  const std::regex re("<" + kind + "\\s+profile_name=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), re); it != std::sregex_iterator();
       ++it) {
    names.insert((*it)[1].str());
  }
  return names;
}

// The table row docs/COMPONENTS.md must hold for a topic.
std::string doc_row(const dds::TopicInfo& t) {
  return std::string("| `") + t.name + "` | `" + t.type_name + "` | `" + t.qos + "` | " +
         t.writers + " | " + t.readers + " |";
}

TEST(TopicTable, NamesAreUniqueAndFound) {
  std::set<std::string> names;
  for (const dds::TopicInfo& t : dds::kTopics) {
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
    EXPECT_EQ(dds::find_topic(t.name), &t);
    EXPECT_EQ(std::string(t.name).rfind("rt/", 0), 0u) << t.name << ": ROS 2 topics start rt/";
  }
  EXPECT_EQ(dds::find_topic("rt/no_such_topic"), nullptr);
  EXPECT_EQ(names.size(), dds::kTopics.size());
}

TEST(TopicTable, EveryProfileIsInQosXml) {
  const std::string xml = read_text("deploy/profiles/qos.xml");
  ASSERT_FALSE(xml.empty());
  const std::set<std::string> writers = profiles(xml, "data_writer");
  const std::set<std::string> readers = profiles(xml, "data_reader");
  for (const dds::TopicInfo& t : dds::kTopics) {
    EXPECT_EQ(writers.count(t.qos), 1u) << t.name << ": no data_writer profile " << t.qos;
    EXPECT_EQ(readers.count(t.qos), 1u) << t.name << ": no data_reader profile " << t.qos;
  }
}

TEST(TopicTable, TypeNamesAreTheGeneratedTypes) {
  for (const dds::TopicInfo& t : dds::kTopics) {
    // "sensor_msgs::msg::dds_::LaserScan_" is the DDS name of sensor_msgs/msg/LaserScan.
    std::string dds_name = dds::with_topic(t, [](auto topic) {
      return std::string(typename decltype(topic)::PubSubType().getName());
    });
    dds_name = std::regex_replace(dds_name, std::regex("::dds_::"), "::");
    dds_name = std::regex_replace(dds_name, std::regex("::"), "/");
    ASSERT_FALSE(dds_name.empty());
    dds_name.pop_back();  // the trailing '_'
    EXPECT_EQ(dds_name, t.type_name) << t.name;
  }
}

TEST(TopicTable, EveryTopicMakesAMatchedWriterAndReader) {
  const kit::ShmGuard shm;
  {
    kit::LoopbackDomain domain("test-topic-table");
    for (const dds::TopicInfo& t : dds::kTopics) {
      const int matched = dds::with_topic(t, [&](auto topic) {
        using Topic = decltype(topic);
        auto* writer = domain.node().make_writer<Topic>();
        auto* reader = domain.node().make_reader<Topic>(
            [](const typename Topic::Type&, const eprosima::fastdds::dds::SampleInfo&) {});
        EXPECT_STREQ(writer->get()->get_topic()->get_name().c_str(), t.name);
        kit::wait_until([&] { return writer->matched() >= 1 && reader->matched() >= 1; }, 5.0);
        return writer->matched();
      });
      EXPECT_GE(matched, 1) << t.name;
    }
  }
  EXPECT_TRUE(shm.new_files().empty());
}

TEST(TopicTable, ComponentsMdListsExactlyTheTable) {
  const std::string md = read_text("docs/COMPONENTS.md");
  const std::size_t start = md.find("\n## Topics\n");
  ASSERT_NE(start, std::string::npos) << "docs/COMPONENTS.md has no '## Topics' section";
  const std::size_t end = md.find("\n## ", start + 1);
  std::istringstream section(md.substr(start, end - start));
  std::vector<std::string> rows;
  for (std::string line; std::getline(section, line);) {
    if (line.rfind("| `rt/", 0) == 0) rows.push_back(line);
  }
  std::string expected;
  std::vector<std::string> expected_rows;
  for (const dds::TopicInfo& t : dds::kTopics) {
    expected_rows.push_back(doc_row(t));
    expected += doc_row(t) + "\n";
  }
  EXPECT_EQ(rows, expected_rows) << "the rows of docs/COMPONENTS.md '## Topics' should be:\n"
                                 << expected;
}

TEST(TopicTable, OtherDocTablesAgree) {
  // "| `rt/a`, `rt/b` | `type` | `profile` (notes) |": each topic's type (when a full
  // name) and profile as in the table.
  const std::regex row(R"(^\| ((?:`rt/\w+`(?:, )?)+) \| `([\w/]+)`(?:, `\w+`)* \| `(\w+)`)");
  const std::regex name("`(rt/\\w+)`");
  DIR* dir = opendir(kit::source_path("docs").c_str());
  ASSERT_NE(dir, nullptr);
  int checked = 0;
  while (dirent* e = readdir(dir)) {
    const std::string file = e->d_name;
    if (file.size() < 3 || file.compare(file.size() - 3, 3, ".md") != 0) continue;
    std::istringstream text(read_text("docs/" + file));
    int line_no = 0;
    for (std::string line; std::getline(text, line);) {
      ++line_no;
      std::smatch m;
      if (!std::regex_search(line, m, row)) continue;
      const std::string names = m[1].str();
      for (auto it = std::sregex_iterator(names.begin(), names.end(), name);
           it != std::sregex_iterator(); ++it) {
        const std::string where = "docs/" + file + ":" + std::to_string(line_no);
        const dds::TopicInfo* t = dds::find_topic((*it)[1].str());
        ASSERT_NE(t, nullptr) << where << ": unknown topic " << (*it)[1].str();
        if (m[2].str().find('/') != std::string::npos) {
          EXPECT_EQ(m[2].str(), t->type_name) << where;
        }
        EXPECT_EQ(m[3].str(), t->qos) << where;
        ++checked;
      }
    }
  }
  closedir(dir);
  EXPECT_GE(checked, 20);  // COMPONENTS.md's 11 rows and the gateway's and viewer's tables
}

}  // namespace
}  // namespace pasillo
