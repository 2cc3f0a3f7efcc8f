// The table parser on the fixed corpus of mutated tables (tests/data/table_corpus, written by
// scripts/make_table_corpus.py; cases.tsv says what each file must give) and on byte-level
// mutations of its valid tables drawn with a fixed seed. Run under ASan + UBSan by the sanitizer
// build, this is where a memory error in the reader would show.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "profiles/lookup_table.h"

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMutationsPerTable = 20;  // byte-level mutations of each valid corpus table
constexpr unsigned kMutationSeed = 17;

const std::string kCorpus = std::string(GK_SOURCE_DIR) + "/tests/data/table_corpus";

struct Case {
  std::string name, kind, expect;
  long line{-1};
};

std::vector<Case> readCases() {
  std::ifstream in(kCorpus + "/cases.tsv");
  std::vector<Case> cases;
  std::string row;
  std::getline(in, row);  // header
  while (std::getline(in, row)) {
    std::istringstream is(row);
    Case c;
    std::string line;
    std::getline(is, c.name, '\t');
    std::getline(is, c.kind, '\t');
    std::getline(is, c.expect, '\t');
    std::getline(is, line, '\t');
    c.line = line == "-" ? -1 : std::stol(line);
    cases.push_back(c);
  }
  return cases;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "<source>:<line>" at the start of msg, followed by ':' or " and"; the line, else -1.
long leadingLine(const std::string& msg, const std::string& source) {
  if (msg.compare(0, source.size() + 1, source + ":") != 0) return -1;
  std::size_t k = source.size() + 1, e = k;
  while (e < msg.size() && std::isdigit(static_cast<unsigned char>(msg[e]))) ++e;
  if (e == k || e >= msg.size() || (msg[e] != ':' && msg.compare(e, 4, " and") != 0)) return -1;
  return std::stol(msg.substr(k, e - k));
}

bool mentionsLine(const std::string& msg, const std::string& source, long line) {
  const std::regex re(std::regex_replace(source, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                      ":" + std::to_string(line) + "([^0-9]|$)");
  return std::regex_search(msg, re);
}

// A loaded table: finite, within +-180 deg, queries and the inverse solve behave.
void expectSaneTable(const LookupTable& t) {
  const auto& n1 = t.motor1Nodes();
  const auto& n2 = t.motor2Nodes();
  ASSERT_GE(n1.size(), 2u);
  ASSERT_GE(n2.size(), 2u);
  EXPECT_TRUE(t.tipGrid().allFinite() && t.tiltGrid().allFinite());
  EXPECT_LE(t.tipGrid().cwiseAbs().maxCoeff(), kPi);
  EXPECT_LE(t.tiltGrid().cwiseAbs().maxCoeff(), kPi);
  EXPECT_TRUE(std::isfinite(t.maxRateGain()));
  for (double u : {0.0, 0.37, 1.0}) {
    const Vec2 tt = t.tipTilt(n1.front() + u * (n1.back() - n1.front()),
                              n2.front() + (1.0 - u) * (n2.back() - n2.front()));
    EXPECT_TRUE(std::isfinite(tt(0)) && std::isfinite(tt(1)));
  }
  try {
    const Vec2 th = motorAnglesForTipTilt(t, t.tipGrid()(1, 1), t.tiltGrid()(1, 1), 0.0, 0.0);
    EXPECT_TRUE(t.contains(th(0), th(1)));
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(firstInvalidUtf8(e.what()), std::string::npos);
  }
  for (const auto& w : t.warnings()) EXPECT_EQ(firstInvalidUtf8(w), std::string::npos) << w;
}

TEST(TableCorpus, EveryCaseGivesWhatCasesTsvSays) {
  const std::vector<Case> cases = readCases();
  ASSERT_GE(cases.size(), 300u) << "run scripts/make_table_corpus.py";
  int loaded = 0, rejected = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + " (" + c.kind + ", expect " + c.expect + ")");
    const std::string path = kCorpus + "/" + c.name;
    try {
      const LookupTable t = LookupTable::fromFile(path);
      ++loaded;
      EXPECT_NE(c.expect, "error") << "loaded";
      expectSaneTable(t);
      if (c.expect == "load") {
        EXPECT_TRUE(t.warnings().empty()) << t.warnings().size() << " warnings";
      }
      if (c.expect == "warn") {
        ASSERT_EQ(t.warnings().size(), 1u);
        EXPECT_TRUE(mentionsLine(t.warnings()[0], path, c.line)) << t.warnings()[0];
      }
    } catch (const std::invalid_argument& e) {
      ++rejected;
      const std::string msg = e.what();
      EXPECT_TRUE(c.expect == "error" || c.expect == "either") << msg;
      EXPECT_EQ(firstInvalidUtf8(msg), std::string::npos) << "message is not UTF-8";
      const long line = leadingLine(msg, path);
      EXPECT_GE(line, 1) << "message does not start with the file and line: " << msg;
      if (c.line > 0) {
        EXPECT_EQ(line, c.line) << msg;
      }
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

TEST(TableCorpus, SeededByteMutationsLoadOrNameALine) {
  std::mt19937 rng(kMutationSeed);
  int cases = 0;
  for (const Case& c : readCases()) {
    if (c.kind != "identity") continue;
    const std::string text = readBytes(kCorpus + "/" + c.name);
    for (int k = 0; k < kMutationsPerTable; ++k, ++cases) {
      std::string m = text;
      std::uniform_int_distribution<std::size_t> pos(0, m.size() - 1);
      std::uniform_int_distribution<int> byte(0, 255), op(0, 3), count(1, 4);
      for (int n = count(rng); n > 0; --n) {
        const std::size_t p = pos(rng) % m.size();
        switch (op(rng)) {
          case 0:
            m[p] = static_cast<char>(byte(rng));
            break;
          case 1:
            m.insert(p, 1, static_cast<char>(byte(rng)));
            break;
          case 2:
            if (m.size() > 1) m.erase(p, 1);
            break;
          default:
            m.insert(p, m.substr(p, std::min<std::size_t>(16, m.size() - p)));
            break;
        }
      }
      const std::string source = "mut" + std::to_string(cases) + ".csv";
      SCOPED_TRACE(source + " from " + c.name);
      try {
        expectSaneTable(LookupTable::fromCsvText(m, source));
      } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_EQ(firstInvalidUtf8(msg), std::string::npos) << "message is not UTF-8";
        EXPECT_GE(leadingLine(msg, source), 1) << msg;
      }
    }
  }
  EXPECT_GE(cases, 200);
}

}  // namespace
}  // namespace gimbalkit
