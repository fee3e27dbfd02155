#pragma once
// Input text in messages: what a user's file or option held, fit for one line.
#include <cstddef>
#include <string>

namespace escapade {

// The length of the valid UTF-8 sequence at s[i] (1 to 4), or 0 where the bytes are not one
// (overlong forms, surrogates and code points past U+10FFFF included: what a strict decoder refuses).
std::size_t utf8_sequence(const std::string& s, std::size_t i);

// A piece of input fit for a one-line message: control characters escaped (\n, \r, \t, \xNN),
// cut to `limit` characters with "..." after.
std::string quote_for_message(const std::string& text, std::size_t limit = 40);

}  // namespace escapade
