#include "cli/usage_hints.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

#include "io/nearest_name.hpp"

namespace imucal::host {
namespace {

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::vector<std::string> flag_names(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* o : cmd.get_options()) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

CLI::App* find_command(CLI::App& app, const std::string& name) {
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(name)) return sub;
  return nullptr;
}

int unknown_command(const CLI::App& app, const std::string& name) {
  std::fprintf(stderr, "imucal: unknown command '%s'%s; `imucal help` lists the commands\n", name.c_str(),
               did_you_mean(name, command_names(app)).c_str());
  return 2;
}

bool looks_like_flag(const std::string& a) {
  if (a.size() < 2 || a[0] != '-') return false;
  if (a[1] == '-') return a.size() > 2 && std::isalpha(static_cast<unsigned char>(a[2]));
  return std::isalpha(static_cast<unsigned char>(a[1])) != 0;
}

}  // namespace

int check_usage(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return -1;
  const std::string first = argv[1];
  if (first == "help") {
    if (argc == 2) {
      std::fputs(app.help().c_str(), stdout);
      return 0;
    }
    const std::string name = argv[2];
    CLI::App* sub = find_command(app, name);
    if (sub == nullptr) return unknown_command(app, name);
    std::fputs(sub->help().c_str(), stdout);
    return 0;
  }
  if (first[0] == '-') {
    const std::string name = first.substr(0, first.find('='));
    if (app.get_option_no_throw(name) != nullptr) return -1;
    std::fprintf(stderr, "imucal: unknown flag '%s'%s; `imucal help` lists the commands\n", name.c_str(),
                 did_you_mean(name, flag_names(app)).c_str());
    return 2;
  }
  CLI::App* sub = find_command(app, first);
  if (sub == nullptr) return unknown_command(app, first);
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (!looks_like_flag(a)) continue;
    const std::string name = a[1] == '-' ? a.substr(0, a.find('=')) : a.substr(0, 2);
    if (sub->get_option_no_throw(name) != nullptr) continue;
    std::fprintf(stderr, "imucal %s: unknown flag '%s'%s; see `imucal help %s`\n", first.c_str(),
                 name.c_str(), did_you_mean(name, flag_names(*sub)).c_str(), first.c_str());
    return 2;
  }
  return -1;
}

}  // namespace imucal::host
