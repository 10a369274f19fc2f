// README's Commands section against the program itself: every subcommand `soilbin --help`
// lists has a usage block there, and that block names every option its own `--help` prints.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace {

std::string output_of(const std::string& args) {
  std::string out;
  std::FILE* pipe = ::popen((std::string(SOILBIN_EXE) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The subcommands of `soilbin --help`: the first word of each line under "Subcommands:".
std::vector<std::string> subcommands() {
  std::vector<std::string> names;
  bool in_list = false;
  for (const std::string& line : lines_of(output_of("--help"))) {
    if (line.rfind("Subcommands:", 0) == 0) { in_list = true; continue; }
    std::smatch m;
    if (in_list && std::regex_search(line, m, std::regex("^  ([a-z]+)\\s"))) names.push_back(m[1]);
  }
  return names;
}

// The long options a subcommand's --help prints (--help itself left out).
std::set<std::string> options_of(const std::string& subcommand) {
  std::set<std::string> options;
  for (const std::string& line : lines_of(output_of(subcommand + " --help"))) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex("^\\s+(-[a-z],)?(--[a-z][a-z0-9-]*)"))) continue;
    if (m[2] != "--help") options.insert(m[2]);
  }
  return options;
}

// README's usage of `soilbin NAME`: the lines of the Commands section's code blocks from the
// one that starts "soilbin NAME" up to the next "soilbin ..." line or the block's end.
std::string usage_in_readme(const std::string& readme, const std::string& name) {
  const std::size_t from = readme.find("\n## Commands\n"), to = readme.find("\n## ", from + 1);
  if (from == std::string::npos) return {};
  std::string usage;
  bool in_block = false, in_usage = false;
  for (const std::string& line : lines_of(readme.substr(from, to == std::string::npos ? std::string::npos : to - from))) {
    if (line.rfind("```", 0) == 0) { in_block = !in_block; in_usage = false; continue; }
    if (!in_block) continue;
    if (line.rfind("soilbin ", 0) == 0) in_usage = line == "soilbin " + name || line.rfind("soilbin " + name + " ", 0) == 0;
    if (in_usage) usage += line + "\n";
  }
  return usage;
}

}  // namespace

TEST(Readme, CommandsListsEverySubcommandAndOption) {
  const std::string readme = soilbin::testing::slurp(std::string(SOILBIN_SOURCE_ROOT) + "/README.md");
  const std::vector<std::string> names = subcommands();
  ASSERT_GE(names.size(), 10u) << "soilbin --help lists " << names.size() << " subcommands: not the list this test reads";
  for (const std::string& name : names) {
    const std::string usage = usage_in_readme(readme, name);
    EXPECT_FALSE(usage.empty()) << "README's Commands section has no usage block starting `soilbin " << name << "`";
    const std::set<std::string> options = options_of(name);
    EXPECT_FALSE(options.empty() && name != "keys") << name << " --help lists no options: not the format this test reads";
    for (const std::string& option : options)
      EXPECT_TRUE(std::regex_search(usage, std::regex(option + "([^a-z0-9-]|$)")))
          << "README's usage of `soilbin " << name << "` lacks " << option << ":\n" << usage;
  }
}

// The reader itself can fail: an option not in a usage block is found missing.
TEST(Readme, TheUsageReaderFindsWhatIsMissing) {
  const std::string readme = "# x\n\n## Commands\n\n```\nsoilbin bed SCENE [--out DIR]\n          [--json]\nsoilbin bedrock\n```\n"
                             "text --quiet\n\n## Layout\n";
  const std::string usage = usage_in_readme(readme, "bed");
  EXPECT_NE(usage.find("--json"), std::string::npos) << usage;
  EXPECT_EQ(usage.find("bedrock"), std::string::npos) << usage;
  EXPECT_EQ(usage.find("--quiet"), std::string::npos) << "prose is not usage";
  EXPECT_TRUE(usage_in_readme(readme, "run").empty());
}
