// The house's layout rules, checked on the tree itself: no function in sim/ or app/ longer
// than 80 lines, no source file longer than 450, each library including only the folders it
// links (geometry/ free of sim/, core/ free of everything of ours). The function counter is tested first on text whose answer is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct LongFunction {
  std::size_t line, lines;  // where its body opens (1-based), and its length from `{` to `}`
};

// Code with comments, string and character literals and preprocessor lines blanked (newlines
// kept, so lines still count).
std::string code_only(const std::string& text) {
  std::string out = text;
  enum { code, line_comment, block_comment, string_lit, char_lit } state = code;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char c = text[k], next = k + 1 < text.size() ? text[k + 1] : '\0';
    switch (state) {
      case code:
        if (c == '/' && next == '/') state = line_comment;
        else if (c == '/' && next == '*') state = block_comment;
        else if (c == '"') state = string_lit;
        else if (c == '\'' && !(k > 0 && std::isxdigit(static_cast<unsigned char>(text[k - 1])))) state = char_lit;
        else continue;
        if (state != code && c != '"' && c != '\'') out[k] = ' ';
        continue;
      case line_comment:
        if (c == '\n') state = code;
        else out[k] = ' ';
        continue;
      case block_comment:
        if (c == '*' && next == '/') {
          out[k] = out[k + 1] = ' ';
          ++k;
          state = code;
        } else if (c != '\n') {
          out[k] = ' ';
        }
        continue;
      case string_lit:
      case char_lit:
        if (c == '\\') {
          out[k] = ' ';
          if (k + 1 < out.size()) out[++k] = ' ';
        } else if (c == (state == string_lit ? '"' : '\'')) {
          state = code;
        } else if (c != '\n') {
          out[k] = ' ';
        }
        continue;
    }
  }
  bool directive = false, line_start = true;  // (a directive ends at a newline not escaped)
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char c = out[k];
    if (line_start && c == '#') directive = true;
    if (c == '\n') {
      directive = directive && k > 0 && out[k - 1] == '\\';
      line_start = true;
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(c))) line_start = false;
    if (directive) out[k] = ' ';
  }
  return out;
}

// Functions (free, member, defined in a class) whose body spans more than `limit` lines. A
// brace opens a function when the text before it, back to the last ';', '{' or '}', has a
// parameter list and is no type, namespace or initializer; braces inside a function are its own.
std::vector<LongFunction> long_functions(const std::string& text, std::size_t limit) {
  const std::string code = code_only(text);
  static const std::regex scope_word(R"(\b(namespace|struct|class|enum|union|extern)\b)");
  enum class Kind { scope, function, inner };
  std::vector<std::pair<Kind, std::size_t>> open;  // each open brace's kind and line
  std::vector<LongFunction> found;
  std::string pending;
  std::size_t line = 1, open_bodies = 0;  // braces open that are not scopes: inside a body
  for (char c : code) {
    if (c == '\n') ++line;
    if (c == '{') {
      Kind kind = Kind::inner;
      if (open_bodies == 0) {
        const bool has_parameters = pending.find(')') != std::string::npos;
        const bool is_scope = std::regex_search(pending.substr(0, pending.find('(')), scope_word);
        const bool is_initializer = pending.find('=') != std::string::npos && pending.find('=') < pending.find('(');
        kind = is_initializer || (!has_parameters && pending.find('=') != std::string::npos) ? Kind::inner
               : has_parameters && !is_scope                                                 ? Kind::function
                                                                                             : Kind::scope;
      }
      if (kind != Kind::scope) ++open_bodies;
      open.push_back({kind, line});
      pending.clear();
    } else if (c == '}') {
      if (!open.empty()) {
        const auto [kind, from] = open.back();
        open.pop_back();
        if (kind != Kind::scope) --open_bodies;
        if (kind == Kind::function) {
          if (line - from + 1 > limit) found.push_back({from, line - from + 1});
        }
      }
      pending.clear();
    } else if (c == ';') {
      pending.clear();
    } else {
      pending += c;
    }
  }
  return found;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> sources(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SOILBIN_SOURCE_ROOT) / folder)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".cpp" || ext == ".hpp" || ext == ".inc") out.push_back(e.path());
  }
  return out;
}

std::string numbered(std::size_t n) {
  std::string text;
  for (std::size_t k = 0; k < n; ++k) text += "  x += " + std::to_string(k) + ";\n";
  return text;
}

}  // namespace

TEST(Layout, TheCounterFindsLongFunctionsAndOnlyThem) {
  // A 12-line body (its braces' lines included), a class with a 6-line member, an initializer
  // list and a lambda that are not functions of their own, a comment, a string and a directive
  // with braces or parentheses.
  const std::string text = "#pragma GCC target(\"avx2\")\nnamespace a {\nstruct S {\n  int f() const {\n" + numbered(4) +
                           "  }\n};\nconst int table[] = {1, 2,\n 3};\n// void g() {\nint g(int x) {\n"
                           "  auto h = [&](int y) {\n    return y;\n  };\n  const char* s = \"}{\";\n" +
                           numbered(5) + "  return h(x);\n}\n}  // namespace a\n";
  const std::vector<LongFunction> over5 = long_functions(text, 5);
  ASSERT_EQ(over5.size(), 2u);
  EXPECT_EQ(over5[0].line, 4u);
  EXPECT_EQ(over5[0].lines, 6u);
  EXPECT_EQ(over5[1].line, 14u);
  EXPECT_EQ(over5[1].lines, 12u);
  EXPECT_EQ(long_functions(text, 6).size(), 1u);
  EXPECT_TRUE(long_functions(text, 12).empty());
}

TEST(Layout, NoFunctionInSimOrAppIsLongerThan80Lines) {
  for (const char* folder : {"sim", "app"})
    for (const fs::path& file : sources(folder))
      for (const LongFunction& f : long_functions(slurp(file), 80))
        ADD_FAILURE() << file.string() << ":" << f.line << ": a function of " << f.lines << " lines (80 at most)";
}

TEST(Layout, NoSourceFileIsLongerThan450Lines) {
  for (const char* folder : {"core", "sim", "geometry", "render", "app", "bench"})
    for (const fs::path& file : sources(folder)) {
      const std::string text = slurp(file);
      const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
      EXPECT_LE(lines, 450u) << file.string();
    }
}

TEST(Layout, EachLibraryIncludesOnlyWhatItStandsOn) {
  const std::regex ours("#include \"(core|sim|geometry|render|app)/");
  auto includes_of = [&](const fs::path& file) {
    std::vector<std::string> out;
    const std::string text = slurp(file);
    for (std::sregex_iterator it(text.begin(), text.end(), ours), end; it != end; ++it) out.push_back((*it)[1]);
    return out;
  };
  const std::vector<std::pair<const char*, std::vector<std::string>>> allowed = {
      {"core", {"core"}}, {"geometry", {"core", "geometry"}}, {"render", {"core", "geometry", "render", "sim"}},
      {"sim", {"core", "geometry", "sim"}}};
  for (const auto& [folder, may] : allowed)
    for (const fs::path& file : sources(folder))
      for (const std::string& used : includes_of(file))
        EXPECT_NE(std::find(may.begin(), may.end(), used), may.end())
            << file.string() << " includes " << used << "/, which " << folder << "/ does not stand on";
}
