// Tests of hvi/io: JSON builder, CSV writer, atomic files, VTP writer and
// the progress line.
#include <catch2/catch.hpp>

#include "hvi/io/atomic_file.hpp"
#include "hvi/io/csv.hpp"
#include "hvi/io/json.hpp"
#include "hvi/io/progress.hpp"
#include "hvi/io/svg.hpp"
#include "hvi/io/vtp.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using hvi::io::json_object;

namespace {

// A unique scratch directory under the system temp directory, removed with
// everything in it when the object goes out of scope.
struct scratch_dir {
  fs::path path;
  scratch_dir() {
    std::random_device rd;
    const auto tag = std::to_string(hvi::io::current_process_id()) + "_" +
                     std::to_string(rd()) + std::to_string(rd());
    path = fs::temp_directory_path() / ("hvi_test_io_" + tag);
    fs::create_directories(path);
  }
  ~scratch_dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  scratch_dir(const scratch_dir&) = delete;
  scratch_dir& operator=(const scratch_dir&) = delete;
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---------------------------------------------------------------------------
// A minimal strict JSON reader, enough to check that json_object's output
// parses back: objects, arrays, strings (with \" \\ \/ \b \f \n \r \t \uXXXX
// for XXXX < 0x80), numbers, true, false, null. No whitespace is accepted,
// since the builder emits none.
struct jvalue {
  enum kind_t { null_k, bool_k, number_k, string_k, array_k, object_k } kind = null_k;
  bool b = false;
  double num = 0.0;
  std::string str;
  std::vector<jvalue> arr;
  std::vector<std::string> keys;  // object members: keys[i] -> values[i]
  std::vector<jvalue> values;

  const jvalue& at(const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return values[i];
    throw std::out_of_range("no key " + key);
  }
};

class jreader {
 public:
  explicit jreader(std::string_view s) : s_(s) {}

  jvalue parse_document() {
    jvalue v = value();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("JSON error at " + std::to_string(i_) + ": " + why);
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  void literal(std::string_view w) {
    if (s_.substr(i_, w.size()) != w) fail("bad literal");
    i_ += w.size();
  }

  jvalue value() {
    jvalue v;
    const char c = peek();
    if (c == '{') {
      v.kind = jvalue::object_k;
      ++i_;
      if (peek() == '}') {
        ++i_;
        return v;
      }
      for (;;) {
        v.keys.push_back(string());
        expect(':');
        v.values.push_back(value());
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.kind = jvalue::array_k;
      ++i_;
      if (peek() == ']') {
        ++i_;
        return v;
      }
      for (;;) {
        v.arr.push_back(value());
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.kind = jvalue::string_k;
      v.str = string();
      return v;
    }
    if (c == 't') {
      literal("true");
      v.kind = jvalue::bool_k;
      v.b = true;
      return v;
    }
    if (c == 'f') {
      literal("false");
      v.kind = jvalue::bool_k;
      return v;
    }
    if (c == 'n') {
      literal("null");
      return v;
    }
    v.kind = jvalue::number_k;
    v.num = number();
    return v;
  }

  std::string string() {
    expect('"');
    std::string out;
    for (;;) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("raw control character");
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = peek();
      ++i_;
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (i_ + 4 > s_.size()) fail("short \\u escape");
          unsigned code = 0;
          for (int k = 0; k < 4; ++k) {
            const char h = s_[i_++];
            if (!std::isxdigit(static_cast<unsigned char>(h))) fail("bad hex");
            code = code * 16 +
                   static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(h))
                                             ? h - '0'
                                             : std::tolower(h) - 'a' + 10);
          }
          if (code >= 0x80) fail("non-ASCII \\u escape not supported by this checker");
          out += static_cast<char>(code);
          break;
        }
        default: fail("bad escape");
      }
    }
  }

  // JSON number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  double number() {
    const std::size_t start = i_;
    const auto digits = [&] {
      const std::size_t d0 = i_;
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
      if (i_ == d0) fail("digit expected");
    };
    if (peek() == '-') ++i_;
    if (peek() == '0') {
      ++i_;
    } else {
      digits();
    }
    if (peek() == '.') {
      ++i_;
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      digits();
    }
    const std::string text(s_.substr(start, i_ - start));
    return std::strtod(text.c_str(), nullptr);
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

jvalue parse_json(const std::string& s) { return jreader(s).parse_document(); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

// ===========================================================================
// json_object

TEST_CASE("json_object: empty object", "[io][json]") {
  CHECK(json_object{}.str() == "{}");
  CHECK(json_object{}.empty());
}

TEST_CASE("json_object: insertion order, types and compact output", "[io][json]") {
  json_object j;
  j.set("zeta", 1).set("alpha", true).set("mid", "x").set("pi", 3.25);
  CHECK(j.str() == R"({"zeta":1,"alpha":true,"mid":"x","pi":3.25})");
  CHECK(j.size() == 4);
  CHECK(j.contains("alpha"));
  CHECK_FALSE(j.contains("beta"));
  CHECK(j.str().find(' ') == std::string::npos);
  CHECK(j.str().find('\n') == std::string::npos);
}

TEST_CASE("json_object: setting an existing key replaces it in place", "[io][json]") {
  json_object j;
  j.set("a", 1).set("b", 2).set("c", 3);
  j.set("b", "two");
  CHECK(j.str() == R"({"a":1,"b":"two","c":3})");
  CHECK(j.size() == 3);
}

TEST_CASE("json_object: literals pick the right overload (bool trap)", "[io][json]") {
  const char* cstr = "pointer";
  const std::string s = "string";
  const std::string_view sv = "view";
  json_object j;
  j.set("lit", "literal")
      .set("ptr", cstr)
      .set("str", s)
      .set("sv", sv)
      .set("t", true)
      .set("f", false)
      .set("zero", 0)
      .set("neg", -3)
      .set("l", 7L)
      .set("u", 5u)
      .set("sz", std::size_t{42})
      .set("dbl", 2.0)
      .set("flt", 0.5f)
      .set("nul", nullptr);
  CHECK(j.str() ==
        R"({"lit":"literal","ptr":"pointer","str":"string","sv":"view","t":true,)"
        R"("f":false,"zero":0,"neg":-3,"l":7,"u":5,"sz":42,"dbl":2,"flt":0.5,)"
        R"("nul":null})");
  const char* null_ptr = nullptr;
  CHECK(json_object{}.set("p", null_ptr).str() == R"({"p":null})");
}

TEST_CASE("json_object: extreme integers are exact", "[io][json]") {
  json_object j;
  j.set("max", std::numeric_limits<std::size_t>::max())
      .set("min", std::numeric_limits<long long>::min());
  CHECK(j.str() == R"({"max":18446744073709551615,"min":-9223372036854775808})");
}

TEST_CASE("json_object: doubles round-trip exactly", "[io][json]") {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -2.5e-9,
                                      6.02214076e23,
                                      1e300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::min(),
                                      -0.0,
                                      123456789012345678.0};
  for (const double v : values) {
    const std::string s = json_object{}.set("v", v).str();
    const jvalue parsed = parse_json(s);
    INFO(s);
    CHECK(same_bits(parsed.at("v").num, v));
  }
  CHECK(json_object{}.set("v", 0.1).str() == R"({"v":0.1})");
  CHECK(json_object{}.set("v", 1e-7).str() == R"({"v":1e-07})");
}

TEST_CASE("json_object: NaN and infinities are written as null", "[io][json]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  json_object j;
  j.set("nan", nan).set("inf", inf).set("minf", -inf);
  j.set("arr", std::vector<double>{1.0, nan, inf});
  CHECK(j.str() == R"({"nan":null,"inf":null,"minf":null,"arr":[1,null,null]})");
  CHECK_NOTHROW(parse_json(j.str()));
}

TEST_CASE("json_object: string escaping", "[io][json]") {
  const std::string nasty = std::string("q\"b\\s/n\nt\tr\rz") + '\0' + "\x01\x1f" + "\x7f" +
                            "\xc3\xa9";  // é in UTF-8
  const std::string s = json_object{}.set("s", nasty).str();
  CHECK(s == "{\"s\":\"q\\\"b\\\\s/n\\u000at\\u0009r\\u000dz\\u0000\\u0001\\u001f\x7f"
             "\xc3\xa9\"}");
  CHECK(parse_json(s).at("s").str == nasty);

  // Keys are escaped too.
  const std::string k = json_object{}.set("a\"b", 1).str();
  CHECK(k == R"({"a\"b":1})");
  CHECK(parse_json(k).at("a\"b").num == 1.0);
}

TEST_CASE("json_object: arrays", "[io][json]") {
  json_object j;
  const std::vector<double> v = {1.5, -2.0, 3e8};
  j.set("vec", v).set("braced", {1.0, 2.0}).set("empty", std::vector<double>{});
  const double raw[] = {0.25, 0.5};
  j.set("span", std::span<const double>(raw));
  CHECK(j.str() ==
        R"({"vec":[1.5,-2,3e+08],"braced":[1,2],"empty":[],"span":[0.25,0.5]})");
  const jvalue p = parse_json(j.str());
  REQUIRE(p.at("vec").arr.size() == 3);
  CHECK(p.at("vec").arr[2].num == 3e8);
  CHECK(p.at("empty").kind == jvalue::array_k);
}

TEST_CASE("json_object: nesting", "[io][json]") {
  json_object inner;
  inner.set("rho", 2700.0).set("name", "Al 6061");
  json_object deeper;
  deeper.set("ok", true);
  inner.set("deeper", deeper);
  json_object outer;
  outer.set("case", "taylor").set("material", inner).set("steps", 10);
  CHECK(outer.str() ==
        R"({"case":"taylor","material":{"rho":2700,"name":"Al 6061","deeper":{"ok":true}},"steps":10})");
  // The nested object is copied when set: later changes do not leak in.
  inner.set("rho", 1.0);
  CHECK(outer.str().find("2700") != std::string::npos);

  const jvalue p = parse_json(outer.str());
  CHECK(p.at("material").at("deeper").at("ok").b);
  CHECK(p.at("material").at("name").str == "Al 6061");
  CHECK(p.at("steps").num == 10.0);
}

TEST_CASE("json checker rejects malformed text", "[io][json]") {
  CHECK_THROWS(parse_json("{\"a\":1,}"));
  CHECK_THROWS(parse_json("{\"a\":nan}"));
  CHECK_THROWS(parse_json("{\"a\":\"x\ny\"}"));
  CHECK_THROWS(parse_json("{\"a\":1}\n"));
}

// ===========================================================================
// csv_writer

TEST_CASE("csv_writer: header and rows to a stream", "[io][csv]") {
  std::ostringstream os;
  hvi::io::csv_writer w(os, {"step", "t", "e"});
  w.row({0.0, 0.0, 1.0});
  w.row(std::vector<double>{1.0, 0.1, 1.0 / 3.0});
  w.row(2L, 2.5e-9, -7);
  CHECK(w.rows_written() == 3);
  CHECK(os.str() ==
        "step,t,e\n"
        "0,0,1\n"
        "1,0.1,0.3333333333333333\n"
        "2,2.5e-09,-7\n");
}

TEST_CASE("csv_writer: full precision and non-finite values", "[io][csv]") {
  std::ostringstream os;
  hvi::io::csv_writer w(os, {"a", "b", "c"});
  const double x = 0.1 + 0.2;
  w.row(x, std::numeric_limits<double>::quiet_NaN(),
        -std::numeric_limits<double>::infinity());
  const std::string line = os.str().substr(os.str().find('\n') + 1);
  CHECK(line == "0.30000000000000004,nan,-inf\n");
  CHECK(same_bits(std::strtod(line.c_str(), nullptr), x));
}

TEST_CASE("csv_writer: header quoting and width checks", "[io][csv]") {
  std::ostringstream os;
  hvi::io::csv_writer w(os, {"plain", "a,b", "say \"hi\""});
  CHECK(os.str() == "plain,\"a,b\",\"say \"\"hi\"\"\"\n");
  CHECK_THROWS_AS(w.row({1.0, 2.0}), std::invalid_argument);
  CHECK_THROWS_AS(w.row(1, 2, 3, 4), std::invalid_argument);
  CHECK(w.rows_written() == 0);
  CHECK_THROWS_AS(hvi::io::csv_writer(os, {}), std::invalid_argument);
}

TEST_CASE("csv_writer: file output", "[io][csv]") {
  scratch_dir dir;
  const fs::path p = dir.path / "history.csv";
  {
    hvi::io::csv_writer w(p, {"x", "y"});
    w.row(1.0, 2.0);
    w.close();
    CHECK_THROWS_AS(w.row(3.0, 4.0), std::logic_error);
  }
  CHECK(slurp(p) == "x,y\n1,2\n");
  {
    hvi::io::csv_writer w(p.string(), {"only"});  // std::string path, truncates
    w.row(5);
  }
  CHECK(slurp(p) == "only\n5\n");
}

TEST_CASE("csv_writer: unopenable file throws naming the path", "[io][csv]") {
  scratch_dir dir;
  const fs::path p = dir.path / "no_such_dir" / "out.csv";
  try {
    hvi::io::csv_writer w(p, {"x"});
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(p.string()) != std::string::npos);
  }
}

// ===========================================================================
// write_atomically

TEST_CASE("write_atomically: writes the content", "[io][atomic]") {
  scratch_dir dir;
  const fs::path p = dir.path / "out.txt";
  hvi::io::write_atomically(p, [](std::ostream& os) { os << "hello\n"; });
  CHECK(slurp(p) == "hello\n");
  // Replaces an existing file.
  hvi::io::write_atomically(p, [](std::ostream& os) { os << "second"; });
  CHECK(slurp(p) == "second");
  CHECK(dir.entries() == 1);
  CHECK(hvi::io::atomic_temp_path(p).string() ==
        p.string() + ".tmp." + std::to_string(hvi::io::current_process_id()));
}

TEST_CASE("write_atomically: a throwing writer leaves no file", "[io][atomic]") {
  scratch_dir dir;
  const fs::path p = dir.path / "out.txt";
  const auto bad = [&](std::ostream& os) {
    os << "partial";
    CHECK(fs::exists(hvi::io::atomic_temp_path(p)));
    throw std::logic_error("boom");
  };
  try {
    hvi::io::write_atomically(p, bad);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find(p.string()) != std::string::npos);
    CHECK(what.find("boom") != std::string::npos);
    // The original exception is nested.
    CHECK_THROWS_AS(std::rethrow_if_nested(e), std::logic_error);
  }
  CHECK_FALSE(fs::exists(p));
  CHECK_FALSE(fs::exists(hvi::io::atomic_temp_path(p)));
  CHECK(dir.entries() == 0);

  // A non-standard exception is reported as std::runtime_error as well.
  CHECK_THROWS_AS(hvi::io::write_atomically(p, [](std::ostream&) { throw 42; }),
                  std::runtime_error);
  CHECK(dir.entries() == 0);
}

TEST_CASE("write_atomically: failure keeps the previous file intact", "[io][atomic]") {
  scratch_dir dir;
  const fs::path p = dir.path / "out.txt";
  hvi::io::write_atomically(p, [](std::ostream& os) { os << "old"; });
  CHECK_THROWS_AS(hvi::io::write_atomically(p,
                                            [](std::ostream& os) {
                                              os << "new and broken";
                                              throw std::runtime_error("x");
                                            }),
                  std::runtime_error);
  CHECK(slurp(p) == "old");
  // A stream error without an exception is detected too.
  CHECK_THROWS_AS(hvi::io::write_atomically(p,
                                            [](std::ostream& os) {
                                              os << "half";
                                              os.setstate(std::ios::badbit);
                                            }),
                  std::runtime_error);
  CHECK(slurp(p) == "old");
  CHECK(dir.entries() == 1);
}

TEST_CASE("write_atomically: missing directory throws naming the path", "[io][atomic]") {
  scratch_dir dir;
  const fs::path p = dir.path / "missing" / "out.txt";
  try {
    hvi::io::write_atomically(p, [](std::ostream& os) { os << "x"; });
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(p.string()) != std::string::npos);
  }
  CHECK(dir.entries() == 0);
}

// ===========================================================================
// write_vtp

namespace {

// The values of a DataArray: the text between the end of its opening tag and
// the next "</DataArray>". `marker` is either text inside the opening tag
// (`Name="rho"`) or an element before it (`<Points>`).
std::string data_array_body(const std::string& file, const std::string& marker) {
  auto m = file.find(marker);
  if (m == std::string::npos) return "<missing>";
  if (marker.front() == '<') m = file.find("<DataArray", m);
  const auto open_end = file.find('>', m);
  const auto close = file.find("</DataArray>", open_end);
  return file.substr(open_end + 1, close - open_end - 1);
}

std::vector<double> numbers_in(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("write_vtp: 2D ascii file is well formed", "[io][vtp]") {
  scratch_dir dir;
  const fs::path p = dir.path / "snap.vtp";
  std::vector<hvi::vec<2>> x, v;
  std::vector<double> rho, pres;
  for (int i = 0; i < 5; ++i) {
    x.emplace_back(0.1 * i, -1.0 / 3.0 * i);
    v.emplace_back(i, 2.0 * i);
    rho.push_back(2700.0 + i);
    pres.push_back(1e9 * i);
  }
  hvi::io::write_vtp(p, x, {{"rho", rho}, {"p", pres}}, {{"v", v}});
  const std::string f = slurp(p);

  CHECK(f.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0) == 0);
  CHECK(f.find("NumberOfPoints=\"5\"") != std::string::npos);
  CHECK(f.find("NumberOfVerts=\"5\"") != std::string::npos);
  CHECK(f.find("Name=\"rho\"") != std::string::npos);
  CHECK(f.find("Name=\"p\"") != std::string::npos);
  CHECK(f.find("Name=\"v\" NumberOfComponents=\"3\"") != std::string::npos);
  CHECK(count_of(f, "<DataArray") == count_of(f, "</DataArray>"));
  CHECK(count_of(f, "<DataArray") == 6);
  CHECK(f.size() > 12);
  CHECK(f.substr(f.size() - 11) == "</VTKFile>\n");

  const auto pts = numbers_in(data_array_body(f, "<Points>"));
  REQUIRE(pts.size() == 15);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(pts[3 * i] == x[i][0]);  // exact: round-trip formatting
    CHECK(pts[3 * i + 1] == x[i][1]);
    CHECK(pts[3 * i + 2] == 0.0);  // padded
  }
  const auto vel = numbers_in(data_array_body(f, "Name=\"v\""));
  REQUIRE(vel.size() == 15);
  CHECK(vel[3 * 4 + 1] == 8.0);
  CHECK(vel[3 * 4 + 2] == 0.0);
  const auto r = numbers_in(data_array_body(f, "Name=\"rho\""));
  CHECK(r == rho);
  CHECK(numbers_in(data_array_body(f, "Name=\"connectivity\"")) ==
        std::vector<double>{0, 1, 2, 3, 4});
  CHECK(numbers_in(data_array_body(f, "Name=\"offsets\"")) ==
        std::vector<double>{1, 2, 3, 4, 5});
  CHECK(dir.entries() == 1);  // no temp file left
}

TEST_CASE("write_vtp: 1D and 3D, span interface, no fields", "[io][vtp]") {
  scratch_dir dir;
  const std::vector<hvi::vec<1>> x1 = {hvi::vec<1>(1.5), hvi::vec<1>(-2.0)};
  hvi::io::write_vtp<1>(dir.path / "a.vtp", std::span<const hvi::vec<1>>(x1));
  const std::string f1 = slurp(dir.path / "a.vtp");
  CHECK(f1.find("NumberOfPoints=\"2\"") != std::string::npos);
  CHECK(numbers_in(data_array_body(f1, "<Points>")) ==
        std::vector<double>{1.5, 0, 0, -2, 0, 0});

  const std::vector<hvi::vec<3>> x3 = {hvi::vec<3>(1, 2, 3)};
  const std::vector<double> s = {7.0};
  hvi::io::write_vtp(dir.path / "b.vtp", x3, {{"s", s}}, {{"x_again", x3}});
  const std::string f3 = slurp(dir.path / "b.vtp");
  CHECK(numbers_in(data_array_body(f3, "<Points>")) == std::vector<double>{1, 2, 3});
  CHECK(numbers_in(data_array_body(f3, "Name=\"x_again\"")) ==
        std::vector<double>{1, 2, 3});

  // Empty particle set still gives a valid file.
  hvi::io::write_vtp(dir.path / "c.vtp", std::vector<hvi::vec<3>>{});
  CHECK(slurp(dir.path / "c.vtp").find("NumberOfPoints=\"0\"") != std::string::npos);
}

TEST_CASE("write_vtp: field names are XML-escaped", "[io][vtp]") {
  scratch_dir dir;
  const std::vector<hvi::vec<2>> x = {hvi::vec<2>(0, 0)};
  const std::vector<double> s = {1.0};
  hvi::io::write_vtp(dir.path / "e.vtp", x, {{"a<b & \"c\"", s}});
  CHECK(slurp(dir.path / "e.vtp").find("Name=\"a&lt;b &amp; &quot;c&quot;\"") !=
        std::string::npos);
}

TEST_CASE("write_vtp: bad fields throw std::invalid_argument", "[io][vtp]") {
  scratch_dir dir;
  const fs::path p = dir.path / "bad.vtp";
  const std::vector<hvi::vec<2>> x(4, hvi::vec<2>::Zero());
  const std::vector<double> ok(4, 1.0), short_field(3, 1.0);
  const std::vector<hvi::vec<2>> long_vec(5, hvi::vec<2>::Zero());

  const auto message_of = [&](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "<no exception>";
  };
  CHECK(message_of([&] {
          hvi::io::write_vtp(p, x, {{"rho", ok}, {"pressure", short_field}});
        }).find("pressure") != std::string::npos);
  CHECK(message_of([&] {
          hvi::io::write_vtp(p, x, {}, {{"velocity", long_vec}});
        }).find("velocity") != std::string::npos);
  CHECK(message_of([&] {
          hvi::io::write_vtp(p, x, {{"rho", ok}}, {{"rho", x}});
        }).find("rho") != std::string::npos);
  CHECK(message_of([&] { hvi::io::write_vtp(p, x, {{"", ok}}); }) != "<no exception>");
  CHECK(dir.entries() == 0);
}

TEST_CASE("write_vtp: raw binary appended data", "[io][vtp]") {
  scratch_dir dir;
  const fs::path p = dir.path / "bin.vtp";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<hvi::vec<2>> x = {hvi::vec<2>(1, 2), hvi::vec<2>(3, nan)};
  const std::vector<double> rho = {10.0, 20.0};
  hvi::io::write_vtp(p, x, {{"rho", rho}}, {}, hvi::io::vtp_encoding::raw_binary);
  const std::string f = slurp(p);
  CHECK(f.find("header_type=\"UInt64\"") != std::string::npos);
  CHECK(f.find("Name=\"rho\" format=\"appended\" offset=\"0\"") != std::string::npos);
  // rho block: 8 + 2*8 = 24 bytes, so the points start at offset 24.
  CHECK(f.find("NumberOfComponents=\"3\" format=\"appended\" offset=\"24\"") !=
        std::string::npos);
  const auto us = f.find("<AppendedData encoding=\"raw\">\n_");
  REQUIRE(us != std::string::npos);
  const char* base = f.data() + f.find('_', us) + 1;

  const auto u64_at = [&](std::size_t off) {
    std::uint64_t v;
    std::memcpy(&v, base + off, 8);
    return v;
  };
  const auto f64_at = [&](std::size_t off) {
    double v;
    std::memcpy(&v, base + off, 8);
    return v;
  };
  CHECK(u64_at(0) == 16);
  CHECK(f64_at(8) == 10.0);
  CHECK(f64_at(16) == 20.0);
  CHECK(u64_at(24) == 48);
  CHECK(f64_at(32) == 1.0);
  CHECK(f64_at(40) == 2.0);
  CHECK(f64_at(48) == 0.0);
  CHECK(f64_at(56) == 3.0);
  CHECK(std::isnan(f64_at(64)));
  // connectivity block after points (24 + 8 + 48 = 80), then offsets (80 + 24).
  CHECK(u64_at(80) == 16);
  CHECK(u64_at(104) == 16);
  std::int64_t off1;
  std::memcpy(&off1, base + 104 + 16, 8);
  CHECK(off1 == 2);
  CHECK(f.substr(f.size() - 11) == "</VTKFile>\n");
}

// ===========================================================================
// progress

TEST_CASE("format_duration", "[io][progress]") {
  using hvi::io::format_duration;
  CHECK(format_duration(3.24) == "3.2 s");
  CHECK(format_duration(41.2) == "41 s");
  CHECK(format_duration(725.0) == "12 min 05 s");
  CHECK(format_duration(3 * 3600 + 7 * 60 + 10) == "3 h 07 min");
  CHECK(format_duration(-1.0) == "?");
  CHECK(format_duration(std::numeric_limits<double>::infinity()) == "?");
}

TEST_CASE("progress: line format, percentage and ETA", "[io][progress]") {
  std::ostringstream os;
  double wall = 100.0;
  hvi::io::progress prog(os, 1e-5, 0.0);
  prog.set_clock([&] { return wall; });
  wall = 110.0;  // 10 s for a quarter of the run: 30 s to go
  CHECK(prog.update(1200, 2.5e-6, 2.7e-9));
  CHECK(os.str() == "step 1200  t = 2.5e-06 s  dt = 2.7e-09 s  25.0%  ETA 30 s\n");
  os.str("");
  wall = 140.0;
  prog.finish(4800, 1e-5);
  CHECK(os.str() == "done: step 4800  t = 1e-05 s  wall 40 s\n");
}

TEST_CASE("progress: restart start time and unknown end", "[io][progress]") {
  std::ostringstream os;
  double wall = 0.0;
  hvi::io::progress prog(os, 10.0, 0.0, 5.0);
  prog.set_clock([&] { return wall; });
  wall = 20.0;
  prog.update(7, 6.0, 0.1);  // 1 of 5 simulated seconds in 20 s: 80 s left
  CHECK(os.str() == "step 7  t = 6 s  dt = 0.1 s  20.0%  ETA 1 min 20 s\n");

  std::ostringstream os2;
  hvi::io::progress no_end(os2, 0.0, 0.0);
  no_end.update(3, 1.0, 0.5);
  CHECK(os2.str() == "step 3  t = 1 s  dt = 0.5 s\n");
}

TEST_CASE("progress: throttled by wall time", "[io][progress]") {
  std::ostringstream os;
  double wall = 0.0;
  hvi::io::progress prog(os, 1.0, 2.0);
  prog.set_clock([&] { return wall; });
  wall = 1.0;
  CHECK_FALSE(prog.update(1, 0.1, 0.1));
  wall = 2.5;
  CHECK(prog.update(2, 0.2, 0.1));
  wall = 4.0;
  CHECK_FALSE(prog.update(3, 0.3, 0.1));
  wall = 4.6;
  CHECK(prog.update(4, 0.4, 0.1));
  CHECK(count_of(os.str(), "\n") == 2);
  CHECK(os.str().find("step 2 ") != std::string::npos);
  CHECK(os.str().find("step 4 ") != std::string::npos);
  prog.finish(5, 0.5);  // not throttled
  CHECK(count_of(os.str(), "\n") == 3);
}

TEST_CASE("progress: quiet prints nothing; real clock works", "[io][progress]") {
  std::ostringstream os;
  hvi::io::progress prog(os, 1.0, 0.0);
  prog.set_quiet(true);
  CHECK(prog.quiet());
  CHECK_FALSE(prog.update(1, 0.5, 0.1));
  prog.finish(2, 1.0);
  CHECK(os.str().empty());

  prog.set_quiet(false);
  CHECK(prog.update(3, 0.5, 0.1));
  CHECK(os.str().rfind("step 3  t = 0.5 s  dt = 0.1 s  50.0%  ETA ", 0) == 0);
  CHECK(prog.elapsed_s() >= 0.0);
}

namespace {
// The smallest thing write_svg_cross_section draws: bodies with x, m, h.
struct fake_body {
  std::vector<hvi::vec<2>> x;
  std::vector<double> m, h;
  std::size_t size() const { return x.size(); }
};
struct fake_solver {
  static constexpr int D = 2;
  std::vector<fake_body> bodies;
  template <class F>
  void for_each_body(F&& f) const {
    for (std::size_t k = 0; k < bodies.size(); ++k) f(bodies[k], k);
  }
};
}  // namespace

TEST_CASE("write_svg_cross_section: one mirrored dot per particle, legend, massless left out", "[io][svg]") {
  fake_solver s;
  s.bodies.resize(2);
  for (int i = 0; i < 5; ++i) {
    s.bodies[0].x.push_back(hvi::vec<2>(1e-3 * i, 2e-3));
    s.bodies[0].m.push_back(i == 4 ? 0.0 : 1.0);  // the last one frozen (massless)
    s.bodies[0].h.push_back(1e-4);
  }
  s.bodies[1].x.push_back(hvi::vec<2>(0.0, 0.0));
  s.bodies[1].m.push_back(1.0);
  s.bodies[1].h.push_back(1e-4);
  const auto path = std::filesystem::temp_directory_path() / "hvi_test_cross_section.svg";
  hvi::io::svg_options o;
  o.title = "a <test> & more";
  hvi::io::write_svg_cross_section(path, s, {"projectile", "plate"}, o);
  std::ifstream in(path);
  const std::string t((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // 4 + 1 particles drawn at +r and -r, plus 2 legend dots.
  CHECK(count_of(t, "<circle") == 2 * 5 + 2);
  CHECK(count_of(t, ">projectile<") == 1);
  CHECK(count_of(t, ">plate<") == 1);
  CHECK(t.find("a &lt;test&gt; &amp; more") != std::string::npos);
  CHECK(t.rfind("</svg>") != std::string::npos);
  // Without the mirror only the particles themselves.
  o.mirror = false;
  hvi::io::write_svg_cross_section(path, s, {"projectile", "plate"}, o);
  std::ifstream in2(path);
  const std::string t2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  CHECK(count_of(t2, "<circle") == 5 + 2);
  std::filesystem::remove(path);
}
