// recover(): a file cut at many offsets (as kill -9 or a power loss leaves it)
// rewritten into a sound file holding exactly the messages of the complete
// chunks before the cut, the attachments and metadata complete before it, and
// a report of what was kept and lost; a flipped byte drops just that chunk.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/recover.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/components/mcap/mcap_sample.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"

namespace pasillo {
namespace mcap {
namespace {

using mcap_test::SampleMessage;

struct Recording {
  Bytes file;
  std::vector<SampleMessage> written;
  std::vector<ChunkIndex> chunks;
  std::vector<AttachmentIndex> attachments;
};

Recording make_recording(Compression compression) {
  Recording r;
  const std::string path = mcap_test::scratch_path("full.mcap");
  McapWriter writer;
  r.written = mcap_test::write_sample(writer, path, compression, 2048, 200, false);
  EXPECT_TRUE(writer.add_attachment("config/navigator.yaml", "application/yaml", 5, 4,
                                    Bytes{'m', ':', ' ', 'n', 'd', '\n'}));
  EXPECT_TRUE(writer.add_metadata("pasillo", {{"version", "0.14"}}));
  for (uint32_t i = 200; i < 400; ++i) {
    SampleMessage m = mcap_test::sample_message(i);
    EXPECT_TRUE(writer.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(),
                             m.data.size()));
    r.written.push_back(std::move(m));
  }
  EXPECT_TRUE(writer.close());
  r.file = mcap_test::read_whole(path);
  std::remove(path.c_str());
  McapReader reader;
  EXPECT_TRUE(reader.open_bytes(r.file, "full.mcap"));
  r.chunks = reader.chunk_indexes();
  r.attachments = reader.attachment_indexes();
  return r;
}

// Messages (in file order) of the chunks that end at or before `cut`.
std::vector<SampleMessage> complete_before(const Recording& r, uint64_t cut) {
  std::size_t count = 0;
  McapReader reader;
  EXPECT_TRUE(reader.open_bytes(r.file, "full.mcap"));
  for (const RecordedMessage& m : reader.messages()) {
    for (const ChunkIndex& c : r.chunks) {
      if (c.chunk_start_offset == m.chunk_offset)
        count += c.chunk_start_offset + c.chunk_length <= cut;
    }
  }
  return std::vector<SampleMessage>(r.written.begin(),
                                    r.written.begin() + static_cast<long>(count));
}

class McapRecover : public ::testing::TestWithParam<Compression> {};

TEST_P(McapRecover, CutAtManyOffsetsGivesExactlyTheCompleteChunks) {
  const Recording r = make_recording(GetParam());
  ASSERT_GE(r.chunks.size(), 20u);
  const std::string out = mcap_test::scratch_path("recovered.mcap");
  int cuts = 0;
  for (uint64_t cut = 40; cut < r.file.size(); cut += 53 + cut % 17) {
    ++cuts;
    std::remove(out.c_str());
    McapReader cut_reader;
    ASSERT_TRUE(cut_reader.open_bytes(
        Bytes(r.file.begin(), r.file.begin() + static_cast<long>(cut)), "cut.mcap"));
    RecoveryReport report;
    std::string error;
    ASSERT_TRUE(recover(cut_reader, out, report, error)) << error;
    const auto want = complete_before(r, cut);
    EXPECT_EQ(report.messages_kept, want.size()) << "cut " << cut;
    EXPECT_EQ(report.input_bytes, cut);
    McapReader recovered;
    ASSERT_TRUE(recovered.open(out)) << recovered.error();
    ASSERT_TRUE(recovered.has_summary());
    const auto problems = recovered.check();
    EXPECT_TRUE(problems.empty()) << "cut " << cut << ": " << problems.front();
    const auto got = recovered.messages();
    ASSERT_EQ(got.size(), want.size()) << "cut " << cut;
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].data, want[i].data) << "cut " << cut << " message " << i;
      ASSERT_EQ(got[i].log_time, want[i].log_time);
      ASSERT_EQ(got[i].sequence, want[i].sequence);
      ASSERT_EQ(recovered.channels().at(got[i].channel_id).topic,
                mcap_test::sample_topics()[want[i].channel_id - 1].topic);
    }
    const bool attachment_complete = cut >= r.attachments[0].offset + r.attachments[0].length;
    EXPECT_EQ(recovered.attachment_indexes().size(), attachment_complete ? 1u : 0u) << cut;
    EXPECT_EQ(report.attachments_kept, attachment_complete ? 1u : 0u);
    if (cut < mcap_test::summary_start(r.file) - 13) {  // cut before Data End's end
      EXPECT_FALSE(report.problems.empty()) << cut;
    }
    if (!want.empty()) {
      EXPECT_EQ(recovered.header().profile, "ros2");
      EXPECT_EQ(report.first_log_time, recovered.statistics()->message_start_time);
    }
  }
  EXPECT_GT(cuts, 100);
  std::remove(out.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRecover,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4),
                         [](const ::testing::TestParamInfo<Compression>& p) {
                           return std::string(
                               p.param == Compression::kNone ? "none" : compression_name(p.param));
                         });

TEST(McapRecoverBadChunk, FlippedByteDropsThatChunkOnly) {
  const Recording r = make_recording(Compression::kNone);
  Bytes bad = r.file;
  const ChunkIndex& c = r.chunks[3];
  bad[c.chunk_start_offset + c.chunk_length - 5] ^= 0x10;
  McapReader reader;
  ASSERT_TRUE(reader.open_bytes(bad, "bad.mcap"));
  const std::string out = mcap_test::scratch_path("recovered.mcap");
  std::remove(out.c_str());
  RecoveryReport report;
  std::string error;
  ASSERT_TRUE(recover(reader, out, report, error)) << error;
  EXPECT_EQ(report.chunks_found, r.chunks.size());
  EXPECT_EQ(report.chunks_kept, r.chunks.size() - 1);
  McapReader in_chunk;
  ASSERT_TRUE(in_chunk.open_bytes(r.file, "full.mcap"));
  std::size_t lost = 0;
  for (const auto& m : in_chunk.messages()) lost += m.chunk_offset == c.chunk_start_offset;
  EXPECT_EQ(report.messages_kept, r.written.size() - lost);
  McapReader recovered;
  ASSERT_TRUE(recovered.open(out));
  EXPECT_TRUE(recovered.check().empty());
  EXPECT_EQ(recovered.messages().size(), r.written.size() - lost);
  std::remove(out.c_str());
}

TEST(McapRecoverOutput, NeverOverwrites) {
  const Recording r = make_recording(Compression::kZstd);
  const std::string out = mcap_test::scratch_path("exists.mcap");
  mcap_test::write_whole(out, Bytes{'x'});
  McapReader reader;
  ASSERT_TRUE(reader.open_bytes(r.file, "full.mcap"));
  RecoveryReport report;
  std::string error;
  EXPECT_FALSE(recover(reader, out, report, error));
  EXPECT_EQ(error.rfind(out + ": cannot create", 0), 0u) << error;
  std::remove(out.c_str());
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
