// The samples' command-line values, parsed strictly: a value that is not exactly what the flag takes is a
// UsageError naming the flag and the value (slc_render, slc_bench and slc_viewer all parse through these,
// and exit with 2 on a UsageError).
#pragma once

#include <slc/slc.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace slcrender {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// An integer in [lo, hi], all of the text (digits, with a leading '-' where lo allows it).
long parseInteger(const std::string& flag, const std::string& text, long lo, long hi);
std::uint32_t parseSeed(const std::string& flag, const std::string& text);
// A finite number > 0, all of the text (subnormal numbers are finite numbers).
float parsePositive(const std::string& flag, const std::string& text);
// A finite number in (0, most].
float parsePositiveAtMost(const std::string& flag, const std::string& text, float most);
// A path: any text but the empty one.
std::string parsePath(const std::string& flag, const std::string& text);
// WxH, each in [1, 16384].
glm::ivec2 parseSize(const std::string& flag, const std::string& text);
// least..most comma-separated finite numbers.
std::vector<float> parseNumbers(const std::string& flag, const std::string& text, std::size_t least, std::size_t most);
// A unit direction from three finite floats, normalized in double so that 1e20-long ones do not overflow.
glm::vec3 parseDirection(const std::string& flag, float x, float y, float z);
bool parseOnOff(const std::string& flag, const std::string& text);
// One of two names: true for `second`, false for `first`; anything else is a UsageError naming both.
bool parseEither(const std::string& flag, const std::string& text, const char* first, const char* second);
// Comma-separated items, none empty.
std::vector<std::string> parseList(const std::string& flag, const std::string& text);
// A number as a person writes it (1e+30, not 1000000000000000019884624838656.000000).
std::string formatNumber(double v);

// A public enum by its name (slc::parse); the error lists every name.
template <class Enum> void parseName(const std::string& flag, const std::string& text, Enum& out) {
    if (!slc::parse(text, out))
        throw UsageError(flag + ": expected " + slc::joinedNames<Enum>(", ") + ", got '" + text + "'");
}

// Comma-separated names of a public enum.
template <class Enum> std::vector<Enum> parseNames(const std::string& flag, const std::string& text) {
    std::vector<Enum> out;
    for (const std::string& item : parseList(flag, text)) {
        Enum value{};
        parseName(flag, item, value);
        out.push_back(value);
    }
    return out;
}

}  // namespace slcrender
