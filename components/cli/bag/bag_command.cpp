// add_bag_command() and run_bag().
#include "components/cli/bag/bag_command.hpp"

#include <iostream>

#include "components/cli/bag/bag.hpp"

namespace pasillo {
namespace cli {

CLI::App* add_bag_command(CLI::App& app, BagOptions* o) {
  CLI::App* bag = app.add_subcommand("bag",
                                     "MCAP recordings: info, export, check, recover "
                                     "(docs/RECORDING.md)");
  bag->require_subcommand(1);
  o->info = bag->add_subcommand(
      "info", "duration, start/end, size, compression, chunks, topics, attachments, metadata");
  o->info->add_option("FILE", o->path, "MCAP recording")->required();
  o->info->add_option("--format", o->info_format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  o->export_cmd =
      bag->add_subcommand("export", "one topic's messages decoded, as JSON lines or CSV (stdout)");
  o->export_cmd->add_option("FILE", o->path, "MCAP recording")->required();
  o->export_cmd->add_option("--topic", o->topic, "topic, /scan or rt/scan")->required();
  o->export_cmd->add_option("--format", o->export_format, "jsonl (default) or csv")
      ->check(CLI::IsMember({"jsonl", "csv"}));
  o->check = bag->add_subcommand(
      "check", "structure, CRCs and indexes; one line per problem; exit 0 sound, 1 problems");
  o->check->add_option("FILE", o->path, "MCAP recording")->required();
  o->recover = bag->add_subcommand(
      "recover", "rewrite a cut recording's complete chunks into a valid, indexed file");
  o->recover->add_option("FILE", o->path, "MCAP recording (cut)")->required();
  o->recover->add_option("-o,--output", o->output, "output file (default FILE.recovered.mcap)");
  return bag;
}

int run_bag(const BagOptions& o) {
  if (*o.info) return run_bag_info(o.path, o.info_format == "json", std::cout, std::cerr);
  if (*o.export_cmd) return run_bag_export(o.path, o.topic, o.export_format, std::cout, std::cerr);
  if (*o.check) return run_bag_check(o.path, std::cout, std::cerr);
  if (*o.recover) return run_bag_recover(o.path, o.output, std::cout, std::cerr);
  return 2;
}

}  // namespace cli
}  // namespace pasillo
