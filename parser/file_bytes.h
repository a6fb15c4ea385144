// Loading a file's bytes: size limit, gzip detection by content, standard input.
#pragma once

#include <string>
#include <string_view>

#include "parser/diagnostic.h"

namespace hanim::parser {

// True when the bytes start with the gzip magic number.
bool isGzip(std::string_view bytes);

// Inflates a gzip stream (several members too). On a truncated or corrupt stream returns
// false with a message; `out` holds what was inflated up to there.
bool gunzip(std::string_view in, std::string& out, std::size_t maxBytes, std::string& error);

// Reads a whole file ("-" = standard input). False with a message when it cannot.
bool readFileBytes(const std::string& path, std::string& out, std::size_t maxBytes,
                   std::string& error);

}  // namespace hanim::parser
