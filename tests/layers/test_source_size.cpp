// The size limits of issue #19 on src/: no source file over 800 lines, no function over 120
// lines (ARCHITECTURE.md, "Sizes"). A function is a brace block opened where every enclosing
// brace is a namespace, class, struct, union, enum or extern block and whose head (the text
// since the previous ';', '{' or '}') holds a ')': member functions written in a class count,
// lambdas count with the function that holds them, brace-initialised tables do not. Comments,
// string and character literals and preprocessor lines are skipped first.
#include <gtest/gtest.h>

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
  int line = 0;  // of the opening brace, 1-based
  int lines = 0;  // opening to closing brace, both counted
  std::string head;
};

// The text with comments, literals and preprocessor lines blanked (newlines kept).
std::string code_only(const std::string& text) {
  std::string out(text.size(), ' ');
  bool line_start = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      out[i] = '\n', line_start = true;
      continue;
    }
    if (line_start && c == '#') {  // a preprocessor line, with its continuations
      for (; i < text.size() && !(text[i] == '\n' && text[i - 1] != '\\'); ++i)
        if (text[i] == '\n') out[i] = '\n';  // a continuation: the line count holds
      if (i < text.size()) out[i] = '\n';
      continue;
    }
    if (c != ' ' && c != '\t') line_start = false;
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') out[i] = '\n';
      ++i;
    } else if (c == '"' || (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(text[i - 1]))))) {
      // A literal ('\'' after a hex digit is a digit separator: 1'000).
      for (++i; i < text.size() && text[i] != c; ++i) {
        if (text[i] == '\\') ++i;
        if (i < text.size() && text[i] == '\n') out[i] = '\n';
      }
    } else {
      out[i] = c;
    }
  }
  return out;
}

// Runs of blanks as one space, none at the ends.
std::string collapsed(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c != ' ' && c != '\t')
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The head without its template parameter lists (`template <class Law> void f(...)` is a
// function, not a class).
std::string without_templates(const std::string& head) {
  std::string out;
  for (std::size_t i = 0; i < head.size(); ++i) {
    if (head.compare(i, 8, "template") == 0 && (i == 0 || !std::isalnum(static_cast<unsigned char>(head[i - 1])))) {
      std::size_t j = head.find('<', i);
      if (j == std::string::npos) break;
      for (int depth = 0; j < head.size(); ++j) {
        depth += head[j] == '<' ? 1 : head[j] == '>' ? -1 : 0;
        if (depth == 0) break;
      }
      i = j;
      continue;
    }
    out += head[i];
  }
  return out;
}

// Whether a head ends in a lambda's introducer (`= [&]`, `([]`), not an array's (`table[]`).
bool ends_in_lambda(const std::string& head) {
  const std::string h = collapsed(head);
  if (h.empty() || h.back() != ']') return false;
  const std::size_t open = h.rfind('[');
  if (open == std::string::npos) return false;
  std::size_t k = open;
  while (k > 0 && h[k - 1] == ' ') --k;
  return k > 0 && !(std::isalnum(static_cast<unsigned char>(h[k - 1])) || h[k - 1] == '_');
}

// The functions of `text` longer than `limit` lines; `balanced` false when the braces do not
// pair up (the count is not to be trusted then).
std::vector<LongFunction> long_functions(const std::string& text, int limit, bool* balanced = nullptr) {
  const std::string code = code_only(text);
  static const std::regex scope_head(R"(^[^(]*\b(namespace|class|struct|union|enum)\b)");
  std::vector<LongFunction> found;
  struct Open {
    bool scope;
    bool function;
    int line;
    std::string head;
  };
  std::vector<Open> open;
  std::string head;
  int line = 1;
  bool paired = true;
  for (std::size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (c == '\n') {
      ++line, head += ' ';
    } else if (c == ';') {
      head.clear();
    } else if (c == '{') {
      bool at_scope = true;
      for (const Open& o : open) at_scope = at_scope && o.scope;
      const std::string bare = without_templates(head);
      // extern "C" { (the literal is blanked): a scope; extern "C" void f() { a function.
      const bool scope = at_scope && (std::regex_search(bare, scope_head) || collapsed(bare) == "extern");
      const bool function = at_scope && !scope && (head.find(')') != std::string::npos || ends_in_lambda(head));
      open.push_back({scope, function, line, head});
      head.clear();
    } else if (c == '}') {
      if (open.empty()) {
        paired = false;
        continue;
      }
      const Open o = open.back();
      open.pop_back();
      // A brace initialiser followed by ',' or '{' (`S() : a_{x}, b_{y} {`): not a body; the
      // head goes on to the body's brace.
      std::size_t next = i + 1;
      while (next < code.size() && std::isspace(static_cast<unsigned char>(code[next]))) ++next;
      if (next < code.size() && (code[next] == ',' || code[next] == '{')) {
        head = o.head + "{}";
        continue;
      }
      if (o.function && line - o.line + 1 > limit) found.push_back({o.line, line - o.line + 1, collapsed(o.head)});
      head.clear();
    } else {
      head += c;
    }
  }
  if (balanced) *balanced = paired && open.empty();
  return found;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_lines(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n';
  return n + (!text.empty() && text.back() != '\n');
}

}  // namespace

TEST(SourceSize, TheCounterFindsALongFunctionAndSkipsTablesCommentsAndLiterals) {
  std::string text = "namespace a {\nstruct S {\n  template <class T>\n  int f(int x) const {\n";
  for (int i = 0; i < 130; ++i) text += "    x += 1;  // { not a brace\n";
  text += "    return x;\n  }\n};\n";
  text += "const int table[] = {\n";
  for (int i = 0; i < 200; ++i) text += "  1,\n";
  text += "};\n/* void g() {\n*/\nvoid h() { const char* s = \"}\"; (void)s; }\n}  // namespace a\n";
  const std::vector<LongFunction> found = long_functions(text, 120);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].line, 4);
  EXPECT_EQ(found[0].lines, 133);
  EXPECT_NE(found[0].head.find("int f(int x) const"), std::string::npos);
  EXPECT_TRUE(long_functions(text, 140).empty());
}

// The shapes a brace counter gets wrong: a constructor whose initialisers use braces, an
// extern "C" function, a lambda at namespace scope without parameters, a continued
// preprocessor line before them (the line numbers must hold), and unpaired braces.
TEST(SourceSize, TheCounterMeasuresInitialiserListsExternFunctionsAndLambdas) {
  const auto body = [](int lines) {
    std::string b;
    for (int i = 0; i < lines; ++i) b += "  x += 1;\n";
    return b;
  };
  std::string text = "#define TWO \\\n  2\n";  // lines 1-2
  text += "struct S {\n  S(int x) : a_{x}, b_{x} {\n" + body(125) + "  }\n  int a_, b_;\n};\n";  // body at line 4
  text += "extern \"C\" int f(int x) {\n" + body(125) + "  return x;\n}\n";
  text += "const auto g = [] {\n" + body(125) + "}();\n";
  text += "extern \"C\" {\nint h(int x) {\n" + body(125) + "  return x;\n}\n}\n";
  text += "int table[] {\n" + body(130) + "};\n";
  bool balanced = false;
  const std::vector<LongFunction> found = long_functions(text, 120, &balanced);
  EXPECT_TRUE(balanced);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].line, 4);
  EXPECT_EQ(found[0].lines, 127);
  EXPECT_NE(found[0].head.find("S(int x) : a_{}, b_{}"), std::string::npos);
  EXPECT_NE(found[1].head.find("int f(int x)"), std::string::npos);
  EXPECT_NE(found[2].head.find("const auto g = []"), std::string::npos);
  EXPECT_NE(found[3].head.find("int h(int x)"), std::string::npos);
  (void)long_functions("void f() {\n}\n}\n", 120, &balanced);
  EXPECT_FALSE(balanced);
  (void)long_functions("void f() {\n{\n}\n", 120, &balanced);
  EXPECT_FALSE(balanced);
}

TEST(SourceSize, NoSourceFileOver800LinesAndNoFunctionOver120) {
  const fs::path src = fs::path(FLAIL_SOURCE_DIR) / "src";
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    ++files;
    const std::string text = read_text(e.path());
    const fs::path rel = fs::relative(e.path(), src.parent_path());
    EXPECT_LE(count_lines(text), 800) << rel.string();
    bool balanced = false;
    const std::vector<LongFunction> found = long_functions(text, 120, &balanced);
    EXPECT_TRUE(balanced) << rel.string() << ": the braces do not pair up for the counter";
    for (const LongFunction& f : found)
      ADD_FAILURE() << rel.string() << ":" << f.line << ": a function of " << f.lines << " lines (at most 120): " << f.head;
  }
  EXPECT_GT(files, 100u);
}
