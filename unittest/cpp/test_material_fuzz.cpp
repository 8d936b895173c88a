// Fuzz test of the material file reader (sph_exlo_material.h): random mutations of the
// shipped material files (potentials/*.sphexlo). Every case must end in one of two ways:
// a MaterialError with a message that names the file, or a list of materials whose
// models evaluate to finite numbers at and around the reference state. Any other
// exception, a crash or a hang fails the test. The seed is fixed, so a failure is
// reproducible: the message names the case, its mutations and the mutated text.

#include "sph_exlo_material.h"
#include "sph_exlo_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace SPHExlo_NS;

#ifndef SPHEXLO_SOURCE_DIR
#define SPHEXLO_SOURCE_DIR "/work/main"
#endif

namespace {

constexpr int NUM_CASES = 12000;
constexpr std::uint64_t SEED = 20261217;
const char *const SOURCE = "fuzz.sphexlo";

// std::mt19937_64 produces the same sequence on every platform; the reductions below are
// written out so that the cases do not depend on the library's distributions either
struct Random {
  std::mt19937_64 gen{SEED};
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(gen() % n); }
  template <class T> const T &pick(const std::vector<T> &v) { return v[below(v.size())]; }
};

std::vector<std::string> shipped_files()
{
  std::vector<std::string> texts;
  std::vector<std::filesystem::path> paths;
  for (const auto &entry : std::filesystem::directory_iterator(SPHEXLO_SOURCE_DIR "/potentials"))
    if (entry.path().extension() == ".sphexlo") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  for (const auto &p : paths) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    texts.push_back(buffer.str());
  }
  return texts;
}

std::vector<std::string> split_lines(const std::string &text)
{
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string join_lines(const std::vector<std::string> &lines)
{
  std::string text;
  for (const auto &l : lines) text += l + "\n";
  return text;
}

// [begin, end) of the words of a text
std::vector<std::pair<std::size_t, std::size_t>> words_of(const std::string &text)
{
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) i++;
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) i++;
    if (i > start) out.emplace_back(start, i);
  }
  return out;
}

bool is_number(const std::string &word)
{
  char *end = nullptr;
  std::strtod(word.c_str(), &end);
  return !word.empty() && end == word.c_str() + word.size();
}

// values that break naive parsers and models
const std::vector<std::string> NASTY_NUMBERS = {
    "nan",
    "NaN",
    "-nan",
    "inf",
    "-inf",
    "infinity",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "-1e309",
    "1e-308",
    "4.9e-324",
    "1e-320",
    "-1e-300",
    "0",
    "-0",
    "0.0",
    "-1",
    "1",
    "1e-30",
    "1e30",
    "1e150",
    "1e154",
    "1e200",
    "0x1p3",
    "0x10",
    "1e",
    "1e+",
    "+",
    "-",
    ".",
    "--1",
    "1..0",
    "1,5",
    "1.0.0",
    "1e1e1",
    "+-0",
    "00000000000000001",
    std::string(400, '9'),
    "0." + std::string(400, '0') + "1",
    std::string(5000, '1'),
    "1" + std::string(3000, '0') + "e-3000",
};

// bytes and snippets to insert
const std::vector<std::string> SNIPPETS = {
    std::string(1, '\0'),
    "\r",
    "\n",
    "\r\n",
    "#",
    "\t",
    " ",
    "\xEF\xBB\xBF",
    "\xC2\xA0",
    "\xFF",
    "end\n",
    "material X\n",
    "material\n",
    "e",
    "-",
    ".",
    "9",
    "\n  density 7850\n",
    "\n  units si\n",
    "\n  strength none\n",
    "\n  failure pmin pmin -1e9\n",
};

// a growing list of the words seen in the shipped files (keywords, styles, keys, names)
std::vector<std::string> vocabulary(const std::vector<std::string> &texts)
{
  std::vector<std::string> vocab = {"material", "end",      "units",   "density",
                                    "eos",      "strength", "failure", "none"};
  for (const auto &text : texts)
    for (const auto &line : split_lines(text)) {
      const std::string code = line.substr(0, line.find('#'));
      for (const auto &w : words_of(code)) {
        const std::string word = code.substr(w.first, w.second - w.first);
        if (!is_number(word) && std::find(vocab.begin(), vocab.end(), word) == vocab.end())
          vocab.push_back(word);
      }
    }
  return vocab;
}

enum Mutation {
  FLIP_BIT,
  SET_BYTE,
  DELETE_BYTES,
  INSERT_SNIPPET,
  DELETE_LINE,
  DUPLICATE_LINE,
  SWAP_LINES,
  TRUNCATE,
  NASTY_NUMBER,
  REPLACE_WORD,
  DUPLICATE_WORD,
  DELETE_WORD,
  FOREIGN_LINE,
  NUM_MUTATIONS
};

const char *const MUTATION_NAMES[NUM_MUTATIONS] = {
    "flip-bit",       "set-byte",    "delete-bytes", "insert-snippet", "delete-line",
    "duplicate-line", "swap-lines",  "truncate",     "nasty-number",   "replace-word",
    "duplicate-word", "delete-word", "foreign-line"};

void mutate(std::string &text, Mutation kind, Random &rnd, const std::vector<std::string> &texts,
            const std::vector<std::string> &vocab)
{
  switch (kind) {
    case FLIP_BIT:
      if (!text.empty()) text[rnd.below(text.size())] ^= static_cast<char>(1u << rnd.below(8));
      break;
    case SET_BYTE:
      if (!text.empty()) text[rnd.below(text.size())] = static_cast<char>(rnd.below(256));
      break;
    case DELETE_BYTES:
      if (!text.empty()) text.erase(rnd.below(text.size()), 1 + rnd.below(16));
      break;
    case INSERT_SNIPPET:
      text.insert(rnd.below(text.size() + 1), rnd.pick(SNIPPETS));
      break;
    case TRUNCATE:
      text.resize(rnd.below(text.size() + 1));
      break;
    case DELETE_LINE:
    case DUPLICATE_LINE:
    case SWAP_LINES:
    case FOREIGN_LINE: {
      auto lines = split_lines(text);
      if (lines.empty()) break;
      const std::size_t i = rnd.below(lines.size());
      if (kind == DELETE_LINE) {
        lines.erase(lines.begin() + i);
      } else if (kind == DUPLICATE_LINE) {
        lines.insert(lines.begin() + rnd.below(lines.size() + 1), lines[i]);
      } else if (kind == SWAP_LINES) {
        std::swap(lines[i], lines[rnd.below(lines.size())]);
      } else {
        const auto other = split_lines(rnd.pick(texts));
        if (!other.empty()) lines.insert(lines.begin() + i, rnd.pick(other));
      }
      text = join_lines(lines);
      break;
    }
    case NASTY_NUMBER:
    case REPLACE_WORD:
    case DUPLICATE_WORD:
    case DELETE_WORD: {
      const auto words = words_of(text);
      if (words.empty()) break;
      std::vector<std::pair<std::size_t, std::size_t>> candidates;
      if (kind == NASTY_NUMBER) {
        for (const auto &w : words)
          if (is_number(text.substr(w.first, w.second - w.first))) candidates.push_back(w);
      }
      if (candidates.empty()) candidates = words;
      const auto w = rnd.pick(candidates);
      const std::size_t len = w.second - w.first;
      if (kind == NASTY_NUMBER)
        text.replace(w.first, len, rnd.pick(NASTY_NUMBERS));
      else if (kind == REPLACE_WORD)
        text.replace(w.first, len, rnd.pick(vocab));
      else if (kind == DUPLICATE_WORD)
        text.insert(w.second, " " + text.substr(w.first, len));
      else
        text.erase(w.first, len);
      break;
    }
    case NUM_MUTATIONS:
      break;
  }
}

// why a parsed material is not valid, or "" when it is
std::string invalid(const Material &m)
{
  if (m.name.empty()) return "empty name";
  if (m.units.empty()) return "empty units";
  if (!(std::isfinite(m.rho0) && m.rho0 > 0.0)) return "density " + format_number(m.rho0);
  if (!m.eos || !m.strength || !m.failure) return "a model is missing";
  if (m.eos->reference_density() != m.rho0) return "eos reference density differs";
  const double c0 = m.eos->reference_sound_speed();
  if (!(std::isfinite(c0) && c0 > 0.0)) return "reference sound speed " + format_number(c0);
  const double G = m.strength->shear_modulus();
  if (!(std::isfinite(G) && G >= 0.0)) return "shear modulus " + format_number(G);
  const double cl = m.reference_longitudinal_speed();
  if (!(std::isfinite(cl) && cl > 0.0)) return "longitudinal speed " + format_number(cl);
  for (double eta : {0.5, 0.9, 1.0, 1.1, 2.0})
    for (double e : {0.0, c0 * c0}) {
      const double p = m.eos->pressure(eta * m.rho0, e);
      const double c2 = m.eos->sound_speed_sq(eta * m.rho0, e);
      if (!std::isfinite(p) || !(std::isfinite(c2) && c2 > 0.0))
        return "eos " + std::string(m.eos->style()) + " at rho/rho0 " + format_number(eta) +
            ", e " + format_number(e) + ": p " + format_number(p) + ", c^2 " + format_number(c2);
    }
  const double y = m.strength->flow_stress(PlasticState());
  if (!(y >= 0.0)) return "flow stress " + format_number(y);
  const double S[6] = {0, 0, 0, 0, 0, 0};
  m.failure->fails(0.0, S, 0.0);
  return "";
}

// why an error message is not acceptable, or "" when it is
std::string bad_message(const std::string &msg)
{
  if (msg.rfind(SOURCE, 0) != 0) return "does not start with the file name";
  if (msg.size() > 1000) return "longer than 1000 characters";
  for (char ch : msg)
    if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f)
      return "holds a control or non-ASCII byte";
  return "";
}

}    // namespace

TEST(MaterialFileFuzz, MutatedShippedFiles)
{
  const auto texts = shipped_files();
  ASSERT_GE(texts.size(), 1u);
  const auto vocab = vocabulary(texts);
  Random rnd;
  int n_valid = 0, n_error = 0, n_failures = 0;
  std::vector<int> per_mutation(NUM_MUTATIONS, 0);
  double slowest = 0.0;
  const auto start = std::chrono::steady_clock::now();

  for (int k = 0; k < NUM_CASES; k++) {
    std::string text = texts[k % texts.size()];
    // the first mutation cycles through every kind, up to three more are random
    std::string applied;
    const int count = 1 + static_cast<int>(rnd.below(4));
    for (int j = 0; j < count; j++) {
      const std::size_t pick = j == 0 ? (k / texts.size()) % NUM_MUTATIONS
                                      : rnd.below(NUM_MUTATIONS);
      const auto kind = static_cast<Mutation>(pick);
      mutate(text, kind, rnd, texts, vocab);
      per_mutation[kind]++;
      applied += std::string(j ? " " : "") + MUTATION_NAMES[kind];
    }

    std::string problem;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const auto mats = parse_material_text(text, SOURCE);
      if (mats.empty()) problem = "no material and no error";
      for (const auto &m : mats) {
        const std::string why = invalid(m);
        if (!why.empty()) {
          problem = "accepted material " + printable(m.name) + " is not valid: " + why;
          break;
        }
      }
      if (problem.empty()) n_valid++;
    } catch (const MaterialError &e) {
      const std::string why = bad_message(e.what());
      if (!why.empty()) problem = "message " + why + ": " + printable(e.what());
      n_error++;
    } catch (const std::exception &e) {
      problem = std::string("exception other than MaterialError: ") + e.what();
    } catch (...) {
      problem = "unknown exception";
    }
    slowest = std::max(
        slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

    if (!problem.empty() && ++n_failures <= 10) {
      std::string shown;
      for (const auto &l : split_lines(text)) shown += "  | " + printable(l) + "\n";
      ADD_FAILURE() << "case " << k << " (mutations: " << applied << "): " << problem
                    << "\nmutated text:\n"
                    << shown.substr(0, 4000);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(n_failures, 0);
  // both outcomes occur, so the mutations neither only break nor only keep the files
  EXPECT_GT(n_valid, NUM_CASES / 20);
  EXPECT_GT(n_error, NUM_CASES / 2);
  for (int kind = 0; kind < NUM_MUTATIONS; kind++)
    EXPECT_GT(per_mutation[kind], NUM_CASES / (2 * NUM_MUTATIONS)) << MUTATION_NAMES[kind];
  // the times are printed, not asserted: bench/material_parse_speed.py measures them
  std::printf("[ fuzz     ] %d cases: %d valid, %d MaterialError, %d failures; %.2f s, "
              "slowest case %.4f s\n",
              NUM_CASES, n_valid, n_error, n_failures, seconds, slowest);
}
