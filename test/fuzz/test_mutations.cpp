// The readers of fuzz_readers.h on mutated copies of the project's own files,
// with a fixed seed: where libFuzzer cannot run (no clang), the same readers
// still meet broken bytes in every test run. Each mutant is read or refused
// with an InputError; an escaping exception fails the test, a crash ends it.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <random>

#include "fuzz/fuzz_readers.h"

namespace grab_tamp::fuzz {
namespace {

constexpr int kMutantsPerSeed = 150;

// One random edit: a byte changed, inserted or removed, a span repeated or cut off.
std::string mutated(std::string text, std::mt19937& rng) {
  const auto at = [&](size_t size) { return std::uniform_int_distribution<size_t>(0, size ? size - 1 : 0)(rng); };
  const char byte = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
  const size_t edits = 1 + at(4);
  for (size_t k = 0; k < edits && !text.empty(); ++k) {
    const size_t i = at(text.size()), span = 1 + at(std::min<size_t>(64, text.size() - i));
    switch (at(5)) {
      case 0: text[i] = byte; break;
      case 1: text.insert(text.begin() + static_cast<long>(i), byte); break;
      case 2: text.erase(i, span); break;
      case 3: text.insert(i, text.substr(i, span)); break;
      default: text.resize(i); break;
    }
  }
  return text;
}

std::vector<std::string> filesIn(const std::string& dir, const std::string& ending) {
  std::vector<std::string> texts;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    if (path.size() >= ending.size() && path.compare(path.size() - ending.size(), ending.size(), ending) == 0)
      texts.push_back(core::readTextFile(path));
  }
  return texts;
}

// Every seed is read as it is; of its mutants, some are refused, none escapes.
void expectMutantsReadOrRefused(const std::vector<std::string>& seeds, const std::function<bool(const std::string&)>& read) {
  ASSERT_FALSE(seeds.empty());
  std::mt19937 rng(7);
  int refused = 0;
  for (const std::string& seed : seeds) {
    EXPECT_TRUE(read(seed)) << "a seed the reader refuses:\n" << seed.substr(0, 200);
    for (int k = 0; k < kMutantsPerSeed; ++k) {
      const std::string mutant = mutated(seed, rng);
      bool read_it = false;
      EXPECT_NO_THROW(read_it = read(mutant)) << "mutant " << k << ":\n" << mutant.substr(0, 400);
      refused += read_it ? 0 : 1;
    }
  }
  EXPECT_GT(refused, 0) << "no mutant was refused: the mutations do not reach the checks";
}

TEST(Mutations, TaskSpecsAreReadOrRefused) {
  expectMutantsReadOrRefused(filesIn(GRAB_TAMP_CONFIG_DIR "/specs", ".yaml"), readTaskSpec);
}

TEST(Mutations, ObservedGraphsAreReadOrRefused) {
  expectMutantsReadOrRefused(filesIn(GRAB_TAMP_CONFIG_DIR "/examples", ".json"), readObservedGraph);
}

TEST(Mutations, VariantsAreReadOrRefused) {
  std::vector<std::string> seeds = filesIn(GRAB_TAMP_SCENES_DIR "/kitchen/variants", ".yaml");
  seeds.resize(std::min<size_t>(seeds.size(), 3));
  expectMutantsReadOrRefused(seeds, readVariant);
}

TEST(Mutations, PddlDomainsAndProblemsAreReadOrRefused) {
  expectMutantsReadOrRefused({gripperDomain()}, readPddlDomain);
  expectMutantsReadOrRefused({gripperProblem()}, readPddlProblem);
}

}  // namespace
}  // namespace grab_tamp::fuzz
