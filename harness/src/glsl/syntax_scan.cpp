#include "glsl/syntax_scan.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>

namespace sg::glsl {

namespace {

// Past this many nested expressions or statements the scanner stops
// descending into a function, so that text made of a million "(" cannot
// exhaust its stack, even a default 8 MB one under AddressSanitizer. The
// depth it then reports is a lower bound, twice the largest the checks
// accept (kMaxSyntaxDepth).
constexpr int kMaxNesting = 2 * kMaxSyntaxDepth;

struct Tok {
  std::string_view text;
  int line = 0;
};

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

constexpr std::array<std::string_view, 22> kOperators = {
    "<<=", ">>=", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&",
    "||",  "^^",  "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "::"};

// Tokens with comments and preprocessor lines left out.
std::vector<Tok> tokenize(std::string_view t) {
  std::vector<Tok> out;
  std::size_t i = 0;
  int line = 1;
  bool line_start = true;
  while (i < t.size()) {
    const char c = t[i];
    if (c == '\n') {
      ++i, ++line, line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
      while (i < t.size() && t[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      i += 2;
      while (i + 1 < t.size() && !(t[i] == '*' && t[i + 1] == '/')) {
        if (t[i] == '\n') ++line;
        ++i;
      }
      i = std::min(t.size(), i + 2);
      continue;
    }
    if (c == '#' && line_start) {
      while (i < t.size() && t[i] != '\n') {
        if (t[i] == '\\' && i + 1 < t.size() && t[i + 1] == '\n') ++line, ++i;
        ++i;
      }
      continue;
    }
    line_start = false;
    std::size_t len = 1;
    if (ident_start(c)) {
      while (i + len < t.size() && ident_char(t[i + len])) ++len;
    } else if (digit(c) || (c == '.' && i + 1 < t.size() && digit(t[i + 1]))) {
      const bool hex = c == '0' && i + 1 < t.size() && (t[i + 1] == 'x' || t[i + 1] == 'X');
      while (i + len < t.size()) {
        const char d = t[i + len];
        const char prev = t[i + len - 1];
        if (ident_char(d) || d == '.' ||
            (!hex && (d == '+' || d == '-') && (prev == 'e' || prev == 'E'))) {
          ++len;
        } else {
          break;
        }
      }
    } else {
      for (std::string_view op : kOperators) {
        if (t.substr(i, op.size()) == op) {
          len = op.size();
          break;
        }
      }
    }
    out.push_back({t.substr(i, len), line});
    i += len;
  }
  return out;
}

bool is_identifier(std::string_view s) { return !s.empty() && ident_start(s.front()); }

const std::set<std::string_view> kQualifiers = {
    "uniform",  "in",        "out",      "inout",     "attribute",     "varying",  "buffer",
    "shared",   "const",     "flat",     "smooth",    "noperspective", "centroid", "sample",
    "patch",    "invariant", "precise",  "highp",     "mediump",       "lowp",     "coherent",
    "volatile", "restrict",  "readonly", "writeonly", "subroutine"};

const std::set<std::string_view> kStatementKeywords = {
    "if",      "else",   "for",   "while",    "do",      "switch", "case",
    "default", "return", "break", "continue", "discard", "struct"};

// Operators of two operands and their precedence, loosest first.
int binary_precedence(std::string_view op) {
  if (op == "||") return 1;
  if (op == "^^") return 2;
  if (op == "&&") return 3;
  if (op == "|") return 4;
  if (op == "^") return 5;
  if (op == "&") return 6;
  if (op == "==" || op == "!=") return 7;
  if (op == "<" || op == ">" || op == "<=" || op == ">=") return 8;
  if (op == "<<" || op == ">>") return 9;
  if (op == "+" || op == "-") return 10;
  if (op == "*" || op == "/" || op == "%") return 11;
  return 0;
}

bool is_assignment(std::string_view op) {
  return op == "=" || op == "+=" || op == "-=" || op == "*=" || op == "/=" || op == "%=" ||
         op == "<<=" || op == ">>=" || op == "&=" || op == "|=" || op == "^=";
}

// "mat4x4" is "mat4" in the checks' spelling, as glslang prints it.
std::string normalised_type(std::string_view type) {
  for (std::string_view prefix : {"mat", "dmat"}) {
    if (type.size() == prefix.size() + 3 && type.starts_with(prefix) &&
        type[prefix.size() + 1] == 'x' && type[prefix.size()] == type[prefix.size() + 2]) {
      return std::string(type.substr(0, prefix.size() + 1));
    }
  }
  return std::string(type);
}

// Scalar components of a basic type; 0 when unknown (a struct is looked up
// by the caller).
long long basic_components(std::string_view type) {
  static const std::set<std::string_view> scalars = {"float", "int", "uint", "bool", "double"};
  if (scalars.count(type) != 0) return 1;
  std::string_view t = type;
  for (std::string_view prefix : {"dvec", "ivec", "uvec", "bvec", "vec"}) {
    if (t.starts_with(prefix) && t.size() == prefix.size() + 1 && t.back() >= '2' &&
        t.back() <= '4')
      return t.back() - '0';
  }
  if (t.starts_with("dmat")) t.remove_prefix(1);
  if (t.starts_with("mat")) {
    t.remove_prefix(3);
    if (t.size() == 1 && t[0] >= '2' && t[0] <= '4') return (t[0] - '0') * (t[0] - '0');
    if (t.size() == 3 && t[1] == 'x' && t[0] >= '2' && t[0] <= '4' && t[2] >= '2' && t[2] <= '4')
      return (t[0] - '0') * (t[2] - '0');
  }
  return 0;
}

// Sizes multiply without overflow: past 2^40 values an array is too large
// for any check to care how much.
constexpr long long kSizeCap = 1LL << 40;
long long times(long long a, long long b) {
  if (a <= 0 || b <= 0) return 0;
  return a > kSizeCap / b ? kSizeCap : std::min(a * b, kSizeCap);
}
long long plus(long long a, long long b) { return std::min(a + b, kSizeCap); }

// A node's height in the syntax tree and the line of its deepest node.
struct Height {
  int height = 0;
  int line = 0;
};

Height deeper(Height a, Height b) { return b.height > a.height ? b : a; }

// One level above `child`, at `line` when the child is a leaf.
Height above(Height child, int line) {
  return {child.height + 1, child.height == 0 ? line : child.line};
}

struct TooDeep {};

class Scanner {
 public:
  Scanner(std::string_view text, ShaderStage stage) : tokens_(tokenize(text)), stage_(stage) {
    match_brackets();
    end_ = tokens_.size();
  }

  SyntaxFacts run() {
    while (pos_ < tokens_.size()) {
      const std::size_t before = pos_;
      external_declaration();
      if (pos_ == before) ++pos_;
    }
    return std::move(facts_);
  }

 private:
  // ---- tokens -------------------------------------------------------------
  std::string_view peek(std::size_t ahead = 0) const {
    return pos_ + ahead < end_ ? tokens_[pos_ + ahead].text : std::string_view();
  }
  int line_here() const {
    if (tokens_.empty()) return 0;
    return tokens_[std::min(pos_, tokens_.size() - 1)].line;
  }
  bool accept(std::string_view s) {
    if (peek() != s) return false;
    ++pos_;
    return true;
  }

  void match_brackets() {
    match_.assign(tokens_.size(), 0);
    std::vector<std::size_t> open;
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      const std::string_view s = tokens_[i].text;
      match_[i] = kNoMatch;
      if (s == "(" || s == "[" || s == "{") {
        open.push_back(i);
      } else if (s == ")" || s == "]" || s == "}") {
        const char want = s == ")" ? '(' : s == "]" ? '[' : '{';
        // A stray closer closes nothing; an opener left open by a mistyped
        // closer stays open, so recovery skips to the end.
        if (!open.empty() && tokens_[open.back()].text[0] == want) {
          match_[open.back()] = i;
          match_[i] = open.back();
          open.pop_back();
        }
      }
    }
  }

  // Past the bracket at pos_ and what it encloses.
  void skip_bracket() {
    if (pos_ >= end_) return;
    const std::size_t m = match_[pos_];
    pos_ = m == kNoMatch || m < pos_ ? end_ : std::min(m + 1, end_);
  }

  // Past the next ';' (or to the end of the enclosing bracket), brackets skipped whole.
  void skip_statement() {
    while (pos_ < end_) {
      const std::string_view s = peek();
      if (s == ";") {
        ++pos_;
        return;
      }
      if (s == "(" || s == "[" || s == "{") {
        skip_bracket();
        continue;
      }
      if (s == ")" || s == "]" || s == "}") return;
      ++pos_;
    }
  }

  // Runs `body` on what the bracket at pos_ encloses, with parsing stopped
  // at its close, then leaves pos_ past the close (at the end when it has
  // none). Every bracketed part is read so, so that a mistake inside one
  // never spills out of it.
  template <class Body>
  void inside_bracket(Body&& body) {
    const std::size_t open = pos_;
    const std::size_t close = match_[open] == kNoMatch ? end_ : std::min(match_[open], end_);
    const std::size_t saved_end = end_;
    end_ = close;
    ++pos_;
    body();
    end_ = saved_end;
    pos_ = std::min(close + 1, end_);
  }

  void note(int depth, int line) {
    if (depth <= facts_.max_depth) return;
    facts_.max_depth = depth;
    facts_.deepest_line = line;
  }

  void note_used(std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to && i < tokens_.size(); ++i) {
      const Tok& t = tokens_[i];
      if (is_identifier(t.text)) facts_.used.emplace(std::string(t.text), t.line);
    }
  }

  // ---- declarations at global scope --------------------------------------
  struct Qualifiers {
    std::string storage;  // uniform, in, out, attribute, varying, buffer, shared, or ""
    std::string interpolation;
    bool is_const = false;
    int location = -1;
  };

  Qualifiers qualifiers() {
    Qualifiers q;
    while (pos_ < end_) {
      const std::string_view s = peek();
      if (s == "layout" && peek(1) == "(") {
        ++pos_;
        layout_list(q);
        continue;
      }
      if (kQualifiers.count(s) == 0) break;
      // An explicit `smooth` is kept: GLSL 3.30 requires the qualifiers'
      // presence to match across stages, and drivers before GLSL 4.40 (Mesa
      // among them) refuse `smooth out` read by a plain `in`.
      if (s == "flat" || s == "noperspective" || s == "smooth") q.interpolation = std::string(s);
      if (s == "const") q.is_const = true;
      if (s == "uniform" || s == "in" || s == "out" || s == "inout" || s == "attribute" ||
          s == "varying" || s == "buffer" || s == "shared")
        q.storage = std::string(s);
      ++pos_;
    }
    return q;
  }

  void layout_list(Qualifiers& q) {
    const std::size_t open = pos_;
    const std::size_t close = match_[open] == kNoMatch ? end_ : match_[open];
    for (std::size_t i = open + 1; i + 2 < close; ++i) {
      if (tokens_[i].text == "location" && tokens_[i + 1].text == "=") {
        q.location = static_cast<int>(int_literal(tokens_[i + 2].text).value_or(-1));
      }
    }
    pos_ = std::min(close + 1, end_);
  }

  static std::optional<long long> int_literal(std::string_view s) {
    if (s.empty() || !digit(s.front())) return std::nullopt;
    std::string text(s);
    while (!text.empty() && (text.back() == 'u' || text.back() == 'U')) text.pop_back();
    char* rest = nullptr;
    const long long v = std::strtoll(text.c_str(), &rest, 0);
    if (rest == nullptr || *rest != '\0') return std::nullopt;
    return v;
  }

  // The value of an array size: an integer literal or a constant of this
  // shader holding one.
  std::optional<long long> constant_int(std::size_t from, std::size_t to) const {
    if (to != from + 1) return std::nullopt;
    const std::string_view s = tokens_[from].text;
    if (auto v = int_literal(s)) return v;
    const auto it = int_constants_.find(std::string(s));
    if (it != int_constants_.end()) return it->second;
    return std::nullopt;
  }

  // "[4][2]" at pos_: appended to `spelling`; the product of the sizes
  // known (0 when one is unknown) is returned.
  long long array_suffix(std::string& spelling) {
    long long product = 1;
    while (peek() == "[") {
      const std::size_t open = pos_;
      const std::size_t close = match_[open] == kNoMatch ? end_ : match_[open];
      spelling += '[';
      if (close > open + 1) {
        const auto n = constant_int(open + 1, close);
        if (n) {
          spelling += std::to_string(*n);
          product = times(product, *n);
        } else {
          for (std::size_t i = open + 1; i < close; ++i) spelling += tokens_[i].text;
          product = 0;
        }
      } else {
        product = 0;  // unsized
      }
      spelling += ']';
      pos_ = std::min(close + 1, end_);
    }
    return product;
  }

  long long components_of(const std::string& type) const {
    if (const long long n = basic_components(type); n > 0) return n;
    const auto it = struct_sizes_.find(type);
    return it == struct_sizes_.end() ? 0 : it->second;
  }

  void external_declaration() {
    if (accept(";")) return;
    if (peek() == "precision") {
      skip_statement();
      return;
    }
    const Qualifiers q = qualifiers();
    if (accept(";")) return;  // layout(std140) uniform;
    if (peek() == "struct") {
      ++pos_;
      const std::string type = struct_definition();
      declarators(q, type, /*global=*/true);
      return;
    }
    if (!is_identifier(peek())) {
      skip_statement();
      return;
    }
    if (peek(1) == "{" && !q.storage.empty()) {
      interface_block(q);
      return;
    }
    std::string type = normalised_type(peek());
    const int type_line = line_here();
    ++pos_;
    array_suffix(type);
    if (is_identifier(peek()) && peek(1) == "(") {
      function(type_line);
      return;
    }
    declarators(q, type, /*global=*/true);
  }

  // After "struct": the name (or "" when anonymous); records its size.
  std::string struct_definition() {
    std::string name;
    if (is_identifier(peek())) name = std::string(tokens_[pos_++].text);
    if (peek() != "{") return name;
    long long size = 0;
    inside_bracket([&] {
      while (pos_ < end_) {
        const std::size_t before = pos_;
        qualifiers();
        if (is_identifier(peek())) {
          std::string member_type = normalised_type(peek());
          ++pos_;
          const long long n = array_suffix(member_type);
          const long long per = components_of(member_type.substr(0, member_type.find('[')));
          while (is_identifier(peek())) {
            ++pos_;
            std::string spelled;
            const long long m = array_suffix(spelled);
            size = plus(size, times(times(per, n > 0 ? n : 1), spelled.empty() ? 1 : m));
            if (!accept(",")) break;
          }
        }
        skip_statement();
        if (pos_ == before) ++pos_;
      }
    });
    if (!name.empty()) struct_sizes_[name] = size;
    return name;
  }

  // `uniform Block { ... } instance[N];`
  void interface_block(const Qualifiers& q) {
    const std::string block(peek());
    const int block_line = line_here();
    ++pos_;
    std::vector<std::string> member_names;
    const std::string members = member_list(member_names);
    skip_bracket();  // the members are the block's; their uses count as uses
    std::string instance;
    int line = block_line;
    if (is_identifier(peek())) {
      instance = std::string(peek());
      line = line_here();
      ++pos_;
    }
    std::string type = block;
    array_suffix(type);
    skip_statement();
    DeclaredVariable v;
    if (q.storage == "uniform") {
      v.kind = StorageKind::uniform_block;
    } else if (q.storage == "in" || (q.storage == "varying" && stage_ != ShaderStage::vertex)) {
      v.kind = StorageKind::input;
    } else if (q.storage == "out" || q.storage == "varying") {
      v.kind = StorageKind::output;
    } else {
      return;  // buffer and shared blocks are no part of any contract here
    }
    v.type = type;
    v.name = instance.empty() ? block : instance;
    v.location = q.location;
    v.interpolation = q.interpolation;
    v.builtin = v.name.starts_with("gl_") || block.starts_with("gl_");
    v.line = line;
    v.block = block;
    v.members = members;
    v.member_names = std::move(member_names);
    facts_.globals.push_back(std::move(v));
  }

  // The members of the block whose "{" is at pos_, as one line of GLSL, and
  // their names (each identifier that ends a declarator: before ';', ',' or
  // '['). pos_ is left where it was.
  std::string member_list(std::vector<std::string>& names) const {
    std::string text;
    if (pos_ >= end_ || tokens_[pos_].text != "{") return text;
    const std::size_t close = match_[pos_] == kNoMatch ? end_ : std::min(match_[pos_], end_);
    int parentheses = 0;
    for (std::size_t i = pos_ + 1; i < close; ++i) {
      const std::string_view t = tokens_[i].text;
      if (t == "(") ++parentheses;
      if (t == ")") --parentheses;
      const std::string_view next = i + 1 < close ? tokens_[i + 1].text : std::string_view();
      if (parentheses == 0 && is_identifier(t) && (next == ";" || next == "," || next == "["))
        names.emplace_back(t);
      const bool tight_before = t == ";" || t == "," || t == "[" || t == "]" || t == ")" ||
                                (t == "(" && i > pos_ + 1 && is_identifier(tokens_[i - 1].text));
      const bool tight_after = !text.empty() && (text.back() == '(' || text.back() == '[');
      if (!text.empty() && !tight_before && !tight_after) text += ' ';
      text += t;
    }
    return text;
  }

  std::optional<StorageKind> kind_of(const Qualifiers& q) const {
    if (q.storage == "uniform") return StorageKind::uniform;
    if (q.storage == "in" || q.storage == "attribute") return StorageKind::input;
    if (q.storage == "out") return StorageKind::output;
    if (q.storage == "varying")
      return stage_ == ShaderStage::vertex ? StorageKind::output : StorageKind::input;
    return std::nullopt;
  }

  // `name[N] = init, name2;` after the type, at global scope or in a body
  // (`level` is the depth of the declaration statement there).
  void declarators(const Qualifiers& q, const std::string& type, bool global, int level = 0) {
    const std::string base = type.substr(0, type.find('['));
    const long long per = components_of(base);
    std::string type_array;
    long long type_elements = 1;
    if (type.find('[') != std::string::npos) {
      type_array = type.substr(type.find('['));
      // Recount the type's own array sizes from its spelling.
      type_elements = 1;
      for (std::size_t i = 0; i < type_array.size(); ++i) {
        if (type_array[i] != '[') continue;
        const long long n = std::atoll(type_array.c_str() + i + 1);
        type_elements = times(type_elements, n);
      }
    }
    Height initialisers;
    bool any_initialiser = false;
    while (is_identifier(peek())) {
      const std::string name(peek());
      const int line = line_here();
      ++pos_;
      std::string spelled = base + type_array;
      const long long elements = times(array_suffix(spelled), type_elements);
      const bool is_array = spelled.find('[') != std::string::npos;
      if (accept("=")) {
        const std::size_t from = pos_;
        Height h = global ? skip_initialiser() : assignment();
        note_used(from, pos_);
        initialisers = deeper(initialisers, above(h, line));  // the assignment node
        any_initialiser = true;
        if (q.is_const && !is_array && (base == "int" || base == "uint") && pos_ == from + 1) {
          if (auto v = int_literal(tokens_[from].text)) int_constants_[name] = *v;
        }
      }
      if (const auto kind = kind_of(q); global && kind) {
        DeclaredVariable v;
        v.kind = *kind;
        v.name = name;
        v.type = spelled;
        v.location = q.location;
        v.interpolation = q.interpolation;
        v.builtin = name.starts_with("gl_");
        v.line = line;
        facts_.globals.push_back(std::move(v));
      } else if (is_array && q.storage.empty() && per > 0 && elements > 0) {
        facts_.private_arrays.push_back({name, line, times(per, elements)});
      }
      if (!accept(",")) break;
    }
    if (!global && any_initialiser) {
      // A declaration with initialisers is a sequence of assignments.
      note(level, line_here());
      note(level - 1 + initialisers.height + 1, initialisers.line);
    }
    if (global) {
      skip_statement();
    } else {
      accept(";");
    }
  }

  // A global initialiser: only its uses matter.
  Height skip_initialiser() {
    while (pos_ < end_ && peek() != "," && peek() != ";") {
      if (peek() == "(" || peek() == "[" || peek() == "{") {
        skip_bracket();
      } else if (peek() == ")" || peek() == "]" || peek() == "}") {
        break;
      } else {
        ++pos_;
      }
    }
    return {};
  }

  // `name(params) { body }` or a prototype; pos_ at the name.
  void function(int line) {
    ++pos_;
    skip_bracket();  // the parameters
    if (peek() != "{") {
      skip_statement();
      return;
    }
    const std::size_t open = pos_;
    const std::size_t close = match_[open] == kNoMatch ? tokens_.size() : match_[open];
    note_used(open, close);
    // The translation unit (1) holds the function (2), whose body is 3.
    note(2, line);
    const std::size_t saved_end = end_;
    try {
      nesting_ = 0;
      compound(3);
    } catch (const TooDeep&) {
      note(kMaxNesting, line_here());
      facts_.depth_is_lower_bound = true;
    }
    end_ = saved_end;
    pos_ = std::min(close == tokens_.size() ? close : close + 1, end_);
  }

  // ---- statements -------------------------------------------------------
  struct Nest {
    explicit Nest(int& n) : n_(n) {
      if (++n_ > kMaxNesting) throw TooDeep{};
    }
    ~Nest() { --n_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    int& n_;
  };

  // `{ ... }` at pos_, its node at `level`.
  void compound(int level) {
    Nest nest(nesting_);
    const int line = line_here();
    inside_bracket([&] {
      bool any = false;
      while (pos_ < end_) {
        const std::size_t before = pos_;
        statement(level + 1);
        any = true;
        if (pos_ == before) ++pos_;
      }
      if (any) note(level, line);
    });
  }

  bool looks_like_declaration() const {
    const std::string_view s = peek();
    if (kQualifiers.count(s) != 0 || s == "struct") return true;
    if (!is_identifier(s) || kStatementKeywords.count(s) != 0 || s == "true" || s == "false")
      return false;
    if (is_identifier(peek(1))) return true;
    // `float[3] a = ...`
    if (peek(1) == "[") {
      const std::size_t m = match_[pos_ + 1];
      return m != kNoMatch && m + 1 < end_ && is_identifier(tokens_[m + 1].text);
    }
    return false;
  }

  // One statement whose node sits at `level`.
  void statement(int level) {
    Nest nest(nesting_);
    const std::string_view s = peek();
    const int line = line_here();
    if (s == "{") {
      compound(level);
    } else if (s == ";") {
      ++pos_;
    } else if (s == "if") {
      ++pos_;
      condition(level + 1);
      statement(level + 1);
      if (accept("else")) statement(level + 1);
    } else if (s == "while") {
      ++pos_;
      note(level, line);
      const bool forever = condition_is_true();
      condition(level + 1);
      const std::size_t body = pos_;
      statement(level + 1);
      if (forever && !can_leave(body, pos_)) facts_.endless_loops.push_back(line);
    } else if (s == "do") {
      ++pos_;
      note(level, line);
      const std::size_t body = pos_;
      statement(level + 1);
      const std::size_t body_end = pos_;
      if (accept("while")) {
        const bool forever = condition_is_true();
        condition(level + 1);
        accept(";");
        if (forever && !can_leave(body, body_end)) facts_.endless_loops.push_back(line);
      }
    } else if (s == "for") {
      for_loop(level, line);
    } else if (s == "switch") {
      ++pos_;
      note(level, line);
      condition(level + 1);
      if (peek() == "{") compound(level + 1);
    } else if (s == "case") {
      ++pos_;
      note(level - 1 + expression().height + 1, line);
      accept(":");
    } else if (s == "default") {
      ++pos_;
      accept(":");
    } else if (s == "return") {
      ++pos_;
      if (peek() != ";") {
        const Height h = expression();
        note(level + h.height, h.line);
      }
      accept(";");
    } else if (s == "break" || s == "continue" || s == "discard") {
      ++pos_;
      accept(";");
    } else if (looks_like_declaration()) {
      const Qualifiers q = qualifiers();
      std::string type;
      if (accept("struct")) {
        type = struct_definition();
      } else {
        type = normalised_type(peek());
        ++pos_;
        array_suffix(type);
      }
      declarators(q, type, /*global=*/false, level);
    } else {
      const Height h = expression();
      note(level - 1 + h.height, h.line);
      if (!accept(";")) skip_statement();
    }
  }

  // `for (init; test; step) body` with its sequence node at `level` and
  // the loop node below it, as glslang builds it.
  void for_loop(int level, int line) {
    ++pos_;
    note(level, line);
    note(level + 1, line);
    if (peek() != "(") return;
    std::size_t init_from = 0, test_from = 0, test_to = 0, step_from = 0, step_to = 0;
    inside_bracket([&] {
      init_from = pos_;
      statement(level + 1);  // the init, a declaration or expression with its ';'
      test_from = pos_;
      if (peek() != ";") note(level + 1 + expression().height, line);
      test_to = pos_;
      accept(";");
      step_from = pos_;
      if (pos_ < end_) note(level + 1 + expression().height, line);
      step_to = pos_;
    });
    const bool forever =
        test_to == test_from || (test_to == test_from + 1 && tokens_[test_from].text == "true");
    const std::size_t body = pos_;
    statement(level + 2);
    if (can_leave(body, pos_)) return;
    if (forever) {
      facts_.endless_loops.push_back(line);
      return;
    }
    runaway_counter(line, {init_from, test_from}, {test_from, test_to}, {step_from, step_to},
                    {body, pos_});
  }

  // ---- loops whose counter runs away ------------------------------------

  struct Span {
    std::size_t from = 0, to = 0;  // tokens [from, to)
    std::size_t size() const { return to > from ? to - from : 0; }
  };

  std::string_view token(std::size_t i) const {
    return i < tokens_.size() ? tokens_[i].text : std::string_view();
  }

  static bool is_number(std::string_view s) {
    return !s.empty() && (std::isdigit(static_cast<unsigned char>(s.front())) ||
                          (s.front() == '.' && s.size() > 1));
  }

  // The value of a number token (int or float, suffixes ignored).
  static double number(std::string_view s) {
    return std::strtod(std::string(s).c_str(), nullptr);
  }

  // Whether `name` is assigned or stepped anywhere in `span`.
  bool changes(std::string_view name, Span span) const {
    static const std::set<std::string_view> assigning = {
        "=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^=", "++", "--"};
    for (std::size_t i = span.from; i < span.to; ++i) {
      if (token(i) != name) continue;
      if (assigning.count(token(i + 1)) > 0) return true;
      if (i > span.from && (token(i - 1) == "++" || token(i - 1) == "--")) return true;
    }
    return false;
  }

  // `for (int i = 0; i < n; i--)`: the test `i OP bound` (or `bound OP i`)
  // with OP one of < <= > >=, a step of `i++`, `++i`, `i--`, `--i`,
  // `i += c` or `i -= c` with a number c that moves i away from the bound
  // or not at all, and a body that never assigns i. Where the start and
  // the bound are both numbers, only a loop that is entered counts.
  void runaway_counter(int line, Span init, Span test, Span step, Span body) {
    if (test.size() != 3) return;
    static const std::map<std::string_view, std::string_view> mirrored = {
        {"<", ">"}, {"<=", ">="}, {">", "<"}, {">=", "<="}};
    std::string_view op = token(test.from + 1);
    if (mirrored.count(op) == 0) return;
    std::string_view counter = token(test.from);
    std::string_view bound = token(test.from + 2);
    if (!is_identifier(counter)) {
      // `8 > i`: the counter on the right.
      std::swap(counter, bound);
      op = mirrored.at(op);
    }
    if (!is_identifier(counter) || bound == counter) return;
    if (!is_number(bound) && !is_identifier(bound)) return;
    double delta = 0;
    std::string step_text;
    for (std::size_t i = step.from; i < step.to; ++i) {
      // "i--", "i -= 1"
      if (step.size() > 2 && i > step.from) step_text += ' ';
      step_text += std::string(token(i));
    }
    if (step.size() == 2 && token(step.from) == counter &&
        (token(step.from + 1) == "++" || token(step.from + 1) == "--")) {
      delta = token(step.from + 1) == "++" ? 1 : -1;
    } else if (step.size() == 2 && token(step.from + 1) == counter &&
               (token(step.from) == "++" || token(step.from) == "--")) {
      delta = token(step.from) == "++" ? 1 : -1;
    } else if (step.size() == 3 && token(step.from) == counter && is_number(token(step.from + 2)) &&
               (token(step.from + 1) == "+=" || token(step.from + 1) == "-=")) {
      delta = number(token(step.from + 2)) * (token(step.from + 1) == "+=" ? 1 : -1);
    } else {
      return;
    }
    const bool upward = op == "<" || op == "<=";
    if (upward ? delta > 0 : delta < 0) return;  // it moves toward its bound
    if (changes(counter, body)) return;
    // The start, where init is `T i = number;` or `i = number;`.
    if (is_number(bound) && init.size() >= 4 && token(init.to - 1) == ";" &&
        token(init.to - 3) == "=" && token(init.to - 4) == counter && is_number(token(init.to - 2))) {
      const double start = number(token(init.to - 2)), end = number(bound);
      const bool entered = op == "<"    ? start < end
                           : op == "<=" ? start <= end
                           : op == ">"  ? start > end
                                        : start >= end;
      if (!entered) return;
    }
    facts_.runaway_loops.push_back({line, std::string(counter),
                                    std::string(counter) + " " + std::string(op) + " " +
                                        std::string(bound),
                                    step_text});
  }

  // `(expression)` at pos_, its node at `level`.
  void condition(int level) {
    if (peek() != "(") return;
    inside_bracket([&] {
      if (pos_ < end_) {
        const Height h = expression();
        note(level - 1 + h.height, h.line);
      }
    });
  }

  // `(true)` or `(((true)))` at pos_.
  bool condition_is_true() const {
    std::size_t i = pos_;
    int parens = 0;
    while (i < end_ && tokens_[i].text == "(") ++i, ++parens;
    if (parens == 0 || i >= end_ || tokens_[i].text != "true") return false;
    ++i;
    for (int k = 0; k < parens; ++k, ++i) {
      if (i >= end_ || tokens_[i].text != ")") return false;
    }
    return true;
  }

  // Whether the tokens hold a break, return or discard anywhere. A break of
  // an inner loop counts too: a missed warning is better than a false one.
  bool can_leave(std::size_t from, std::size_t to) const {
    for (std::size_t i = from; i < to && i < tokens_.size(); ++i) {
      const std::string_view s = tokens_[i].text;
      if (s == "break" || s == "return" || s == "discard" || s == "terminateInvocation")
        return true;
    }
    return false;
  }

  // ---- expressions ------------------------------------------------------
  // Each returns the height of the expression's tree: operators, calls,
  // indexing and member selection are nodes; names, literals and
  // parentheses are not.
  Height expression() {
    Height h = assignment();
    while (peek() == ",") {
      const int line = line_here();
      ++pos_;
      h = above(deeper(h, assignment()), line);
    }
    return h;
  }

  Height assignment() {
    Nest nest(nesting_);
    Height h = conditional();
    if (is_assignment(peek())) {
      const int line = line_here();
      ++pos_;
      h = above(deeper(h, assignment()), line);
    }
    return h;
  }

  Height conditional() {
    Height h = binary(1);
    if (peek() == "?") {
      const int line = line_here();
      ++pos_;
      Height a = expression();
      accept(":");
      Height b = assignment();
      h = above(deeper(h, deeper(a, b)), line);
    }
    return h;
  }

  // Precedence climbing: a chain of one precedence is a loop, not a
  // recursion, so "a + a + ... + a" of any length costs no stack.
  Height binary(int min_precedence) {
    Height lhs = unary();
    for (;;) {
      const int p = binary_precedence(peek());
      if (p == 0 || p < min_precedence) return lhs;
      const int line = line_here();
      ++pos_;
      const Height rhs = binary(p + 1);
      lhs = above(deeper(lhs, rhs), line);
    }
  }

  Height unary() {
    Nest nest(nesting_);
    const std::string_view s = peek();
    if (s == "+" || s == "-" || s == "!" || s == "~" || s == "++" || s == "--") {
      const int line = line_here();
      ++pos_;
      return above(unary(), line);
    }
    return postfix();
  }

  Height postfix() {
    Height h = primary();
    for (;;) {
      const std::string_view s = peek();
      const int line = line_here();
      if (s == "[") {
        h = above(deeper(h, bracketed()), line);
      } else if (s == ".") {
        ++pos_;
        if (is_identifier(peek())) ++pos_;
        if (peek() == "(") {  // .length()
          skip_bracket();
        }
        h = above(h, line);
      } else if (s == "++" || s == "--") {
        ++pos_;
        h = above(h, line);
      } else {
        return h;
      }
    }
  }

  // `[expression]` or `(arguments)` at pos_: the tallest of its contents.
  Height bracketed() {
    Height h;
    inside_bracket([&] {
      if (pos_ < end_) h = expression();
    });
    return h;
  }

  // `(a, b, c)` of a call at pos_: the tallest argument (the commas here
  // are no operators).
  Height arguments() {
    Height h;
    inside_bracket([&] {
      while (pos_ < end_) {
        const std::size_t before = pos_;
        h = deeper(h, assignment());
        if (!accept(",") && pos_ == before) ++pos_;
      }
    });
    return h;
  }

  Height primary() {
    const std::string_view s = peek();
    const int line = line_here();
    if (s == "(") return bracketed();
    if (is_identifier(s)) {
      ++pos_;
      if (peek() == "[") {  // `float[3](...)`: an array constructor
        const std::size_t m = match_[pos_];
        if (m != kNoMatch && m + 1 < end_ && tokens_[m + 1].text == "(") {
          pos_ = m + 1;
          return above(arguments(), line);
        }
      }
      if (peek() == "(") return above(arguments(), line);  // a call or constructor
      return {};
    }
    if (!s.empty() && s != ";" && s != "," && s != ")" && s != "]" && s != "}" && s != ":" &&
        s != "?" && s != "{" && binary_precedence(s) == 0 && !is_assignment(s))
      ++pos_;  // a literal, or a stray token glslang will complain about
    return {};
  }

  static constexpr std::size_t kNoMatch = static_cast<std::size_t>(-1);

  std::vector<Tok> tokens_;
  std::vector<std::size_t> match_;
  ShaderStage stage_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;  // parsing stops here (the close of the bracket being read)
  int nesting_ = 0;
  std::map<std::string, long long> struct_sizes_;
  std::map<std::string, long long> int_constants_;
  SyntaxFacts facts_;
};

}  // namespace

SyntaxFacts scan_syntax(std::string_view text, ShaderStage stage) {
  try {
    return Scanner(text, stage).run();
  } catch (...) {
    return {};  // out of memory: the compile that follows will say so
  }
}

}  // namespace sg::glsl
