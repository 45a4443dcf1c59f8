#pragma once
// The InputError that f throws, for tests of the messages of bad input (file, line, key); a
// failure of the test when f throws none.
#include "core/InputError.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace marea {

inline InputError errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError was thrown";
    return InputError("", 0, "", "");
}

} // namespace marea
