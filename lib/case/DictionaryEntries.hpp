#pragma once
// ModelEntries on a YAML sub-dictionary: how the models of lib/sph read their entries.
#include "case/Dictionary.hpp"
#include "core/ModelEntries.hpp"

namespace marea {

class DictionaryEntries final : public ModelEntries {
public:
    explicit DictionaryEntries(Dictionary dict) : dict_(std::move(dict)) {}

    bool has(const std::string& key) const override { return dict_.has(key); }
    double number(const std::string& key, double fallback, double min, double max) const override
    {
        return dict_.getNumber(key, fallback, Range::between(min, max));
    }
    double requiredNumber(const std::string& key, double min, double max) const override
    {
        return dict_.getNumber(key, Range::between(min, max));
    }
    int integer(const std::string& key, int fallback, int min, int max) const override
    {
        return dict_.getInteger(key, fallback, Range::between(min, max));
    }
    std::string choice(const std::string& key, const std::vector<std::string>& choices,
                       const std::string& fallback) const override
    {
        return dict_.getChoice(key, choices, fallback);
    }
    [[noreturn]] void fail(const std::string& key, const std::string& problem, const std::string& hint) const override
    {
        dict_.fail(key, problem, hint);
    }

    const Dictionary& dictionary() const { return dict_; }

private:
    Dictionary dict_;
};

} // namespace marea
