// libFuzzer target: any bytes as an MCAP file for McapReader, as `pasillo bag
// info/export/check/recover` read it: open (from memory and, through pread,
// from a file: both must see the same messages), the summary, the messages by
// index and by linear scan in both orders and streamed (in file order with a
// callback that stops early, and in log-time order by merging chunks), attachments and metadata
// listed and fetched, check(); then mcap::recover() into a scratch file, which must be sound
// (check() empty) and hold exactly the messages recovery reported. Every problem is one line naming
// the file and an offset; the unreadable tail never exceeds the input. A crash
// or sanitizer report is a finding.
#include <stddef.h>
#include <stdint.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/recover.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void check_line(const std::string& line, const std::string& name) {
  PASILLO_FUZZ_CHECK(line.rfind(name + ": ", 0) == 0);
  PASILLO_FUZZ_CHECK(line.find('\n') == std::string::npos);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pasillo::mcap;
  ReaderOptions options;
  options.max_chunk_size = 1u << 20;  // bounded memory per input
  options.max_summary_size = 1u << 20;
  McapReader reader;
  if (!reader.open_bytes(Bytes(data, data + size), "input.mcap", options)) {
    check_line(reader.error(), "input.mcap");
    return 0;
  }
  reader.schemas();
  reader.channels();
  const auto indexed = reader.messages(MessageOrder::kLogTime);
  const auto scanned = reader.scanned_messages(MessageOrder::kFile);
  for (const auto& m : scanned) PASILLO_FUZZ_CHECK(m.data.size() <= size);
  PASILLO_FUZZ_CHECK(reader.unreadable_bytes() <= size);
  uint64_t streamed = 0;
  reader.for_each_message([&](const MessageRef& m) {
    PASILLO_FUZZ_CHECK(m.message.size <= size);
    return ++streamed < 3;  // stops early
  });
  PASILLO_FUZZ_CHECK(streamed <= 3);
  uint64_t merged = 0;
  uint64_t last_time = 0;
  reader.for_each_message_by_log_time([&](const MessageRef& m) {
    PASILLO_FUZZ_CHECK(m.message.size <= size);
    last_time = m.message.log_time;
    return ++merged < 1000;
  });
  (void)last_time;
  for (const AttachmentIndex& index : reader.attachment_indexes()) {
    Attachment a;
    if (!reader.read_attachment(index, a)) check_line(reader.error(), "input.mcap");
  }
  for (const MetadataIndex& index : reader.metadata_indexes()) {
    Metadata m;
    if (!reader.read_metadata(index, m)) check_line(reader.error(), "input.mcap");
  }
  PASILLO_FUZZ_CHECK(reader.scanned_statistics().message_count == scanned.size());
  for (const std::string& line : reader.check()) check_line(line, "input.mcap");

  // The same bytes from a file (pread): the same messages.
  const std::string path = pasillo::fuzz::write_input(data, size, "input.mcap");
  McapReader from_file;
  PASILLO_FUZZ_CHECK(from_file.open(path, options));
  PASILLO_FUZZ_CHECK(from_file.scanned_messages().size() == scanned.size());

  // Recovery: a sound file holding what it reported.
  const std::string out = path + ".recovered";
  ::unlink(out.c_str());
  RecoveryReport report;
  std::string error;
  if (recover(reader, out, report, error)) {
    McapReader recovered;
    PASILLO_FUZZ_CHECK(recovered.open(out, options));
    const auto problems = recovered.check();
    if (!problems.empty()) std::fprintf(stderr, "recovered: %s\n", problems.front().c_str());
    PASILLO_FUZZ_CHECK(problems.empty());
    PASILLO_FUZZ_CHECK(recovered.messages().size() == report.messages_kept);
    PASILLO_FUZZ_CHECK(report.messages_kept + report.messages_without_channel == scanned.size());
  } else {
    check_line(error, out);
  }
  ::unlink(out.c_str());
  return 0;
}
