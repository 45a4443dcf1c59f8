// The fuzz target without libFuzzer, for gcc builds and CI: runs every file of the corpus,
// then a fixed number of mutations of them (byte flips, insertions, deletions, spliced
// lines) from a fixed seed, so a run is the same every time and takes a few seconds.
// Usage: fuzzDictionary [-runs N] [-seed S] [-max_total_time SECONDS] CORPUS_DIR|FILE...
// A crash aborts with the mutated input written to ./crash-fuzzDictionary (and its bytes
// printed), to be replayed as a corpus file.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Bytes that matter to YAML and to the readers' number and vector syntax.
const std::string interesting = ":{}[](),-#&*!|>'\"%@` \t\n0123456789.eE+-";

std::string mutate(std::string text, const std::vector<std::string>& corpus, std::mt19937_64& random)
{
    const auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random); };
    const std::size_t edits = 1 + pick(8);
    for (std::size_t e = 0; e < edits; ++e) {
        const std::size_t at = text.empty() ? 0 : pick(text.size() + 1);
        switch (pick(6)) {
        case 0: // flip a bit
            if (!text.empty()) text[std::min(at, text.size() - 1)] ^= static_cast<char>(1u << pick(8));
            break;
        case 1: // insert a YAML-significant byte
            text.insert(at, 1, interesting[pick(interesting.size())]);
            break;
        case 2: // insert any byte
            text.insert(at, 1, static_cast<char>(pick(256)));
            break;
        case 3: // delete a run of bytes
            if (!text.empty()) text.erase(std::min(at, text.size() - 1), 1 + pick(16));
            break;
        case 4: { // splice in a piece of another corpus file
            const std::string& other = corpus[pick(corpus.size())];
            if (other.empty()) break;
            const std::size_t from = pick(other.size());
            text.insert(at, other.substr(from, 1 + pick(64)));
            break;
        }
        default: // repeat a piece (deep nesting, long lines)
            if (!text.empty()) {
                const std::size_t from = pick(text.size());
                const std::string piece = text.substr(from, 1 + pick(8));
                for (std::size_t k = pick(64); k > 0; --k) text.insert(at, piece);
            }
        }
    }
    return text;
}

void runOne(const std::string& input)
{
    // Kept on disk before the run: an abort inside the target leaves it for replay.
    std::ofstream("crash-fuzzDictionary", std::ios::binary | std::ios::trunc) << input;
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

} // namespace

int main(int argc, char** argv)
{
    long long runs = 3000;
    std::uint64_t seed = 20240601;
    double maxSeconds = 60.0;
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "-runs" && i + 1 < argc)
            runs = std::atoll(argv[++i]);
        else if (arg == "-seed" && i + 1 < argc)
            seed = std::strtoull(argv[++i], nullptr, 10);
        else if (arg == "-max_total_time" && i + 1 < argc)
            maxSeconds = std::atof(argv[++i]);
        else
            inputs.emplace_back(arg);
    }
    std::vector<std::string> corpus;
    for (const auto& input : inputs) {
        if (fs::is_directory(input)) {
            std::vector<fs::path> files;
            for (const auto& entry : fs::directory_iterator(input))
                if (entry.is_regular_file()) files.push_back(entry.path());
            std::sort(files.begin(), files.end()); // directory order differs between machines
            for (const auto& f : files) corpus.push_back(readFile(f));
        } else {
            corpus.push_back(readFile(input));
        }
    }
    if (corpus.empty()) {
        std::cerr << "fuzzDictionary: no corpus given (a directory or files)\n";
        return 1;
    }
    for (const auto& text : corpus) runOne(text);
    std::mt19937_64 random(seed);
    const auto start = std::chrono::steady_clock::now();
    long long done = 0;
    for (; done < runs; ++done) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > maxSeconds) break;
        const std::string& base = corpus[std::uniform_int_distribution<std::size_t>(0, corpus.size() - 1)(random)];
        runOne(mutate(base, corpus, random));
    }
    fs::remove("crash-fuzzDictionary");
    std::cout << "fuzzDictionary: " << corpus.size() << " corpus files and " << done << " mutations (seed " << seed
              << "), no crash\n";
    return 0;
}
