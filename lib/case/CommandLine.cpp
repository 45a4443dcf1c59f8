#include "case/CommandLine.hpp"

#include <algorithm>

namespace marea {

std::vector<std::string> openFoamStyleArguments(int argc, char** argv, const std::vector<std::string>& longNames)
{
    std::vector<std::string> out;
    for (int i = 0; i < argc; ++i) {
        std::string arg = argv[i];
        const bool singleDash = i > 0 && arg.size() > 2 && arg[0] == '-' && arg[1] != '-';
        if (singleDash) {
            const std::string name = arg.substr(1, arg.find('=') - 1);
            if (std::find(longNames.begin(), longNames.end(), name) != longNames.end()) arg.insert(arg.begin(), '-');
        }
        out.push_back(std::move(arg));
    }
    return out;
}

std::vector<char*> argumentPointers(std::vector<std::string>& arguments)
{
    std::vector<char*> pointers;
    for (auto& a : arguments) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    return pointers;
}

} // namespace marea
