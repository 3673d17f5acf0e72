#include "flags.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace slcrender {

namespace {
// Whether text starts as a number is written: a digit, or a minus sign or point and a digit. strtol and strtof
// would also skip leading white space and take a '+' sign (" 96", "+96"), which a strict parser refuses.
bool startsAsNumber(const std::string& text) {
    std::size_t i = text.empty() || text[0] != '-' ? 0 : 1;
    if (i < text.size() && text[i] == '.') ++i;
    return i < text.size() && text[i] >= '0' && text[i] <= '9';
}
// strtof of all of text, if it is a finite decimal float. A subnormal value (1e-38) is one, although strtof
// reports ERANGE for it: only a result that overflows to infinity is out of range. C's hexadecimal floats
// (0x10, 0x1p4), which strtof also reads, are refused, as the integer flags refuse 0x10.
bool parseFloat(const std::string& text, float& out) {
    if (!startsAsNumber(text) || text.find_first_of("xX") != std::string::npos) return false;
    char* end = nullptr;
    out = std::strtof(text.c_str(), &end);
    return *end == '\0' && std::isfinite(out);
}
}  // namespace

long parseInteger(const std::string& flag, const std::string& text, long lo, long hi) {
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (!startsAsNumber(text) || *end != '\0' || errno != 0 || value < lo || value > hi) {
        std::ostringstream why;
        why << flag << ": expected an integer in [" << lo << ", " << hi << "], got '" << text << "'";
        throw UsageError(why.str());
    }
    return value;
}

std::uint32_t parseSeed(const std::string& flag, const std::string& text) {
    return std::uint32_t(parseInteger(flag, text, 0, 4294967295L));
}

float parsePositive(const std::string& flag, const std::string& text) {
    float value = 0.0f;
    if (!parseFloat(text, value) || !(value > 0.0f))
        throw UsageError(flag + ": expected a finite number > 0, got '" + text + "'");
    return value;
}

float parsePositiveAtMost(const std::string& flag, const std::string& text, float most) {
    const float value = parsePositive(flag, text);
    if (!(value <= most))
        throw UsageError(flag + ": expected a number in (0, " + std::to_string(most) + "], got '" + text + "'");
    return value;
}

std::string parsePath(const std::string& flag, const std::string& text) {
    if (text.empty()) throw UsageError(flag + ": expected a file path, got an empty one (an unset shell variable?)");
    return text;
}

glm::ivec2 parseSize(const std::string& flag, const std::string& text) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError(flag + ": expected WxH, got '" + text + "'");
    const long w = parseInteger(flag + " (width)", text.substr(0, x), 1, 16384);
    const long h = parseInteger(flag + " (height)", text.substr(x + 1), 1, 16384);
    return {int(w), int(h)};
}

std::vector<float> parseNumbers(const std::string& flag, const std::string& text, std::size_t least, std::size_t most) {
    std::vector<float> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        float v = 0.0f;
        if (!parseFloat(item, v))
            throw UsageError(flag + ": '" + item + "' is not a finite number (in '" + text + "')");
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() < least || out.size() > most)
        throw UsageError(flag + ": expected " + std::to_string(least) +
                         (least == most ? "" : " to " + std::to_string(most)) + " comma-separated numbers, got " +
                         std::to_string(out.size()));
    return out;
}

// A number as a person writes it (1e+30, not 1000000000000000019884624838656.000000).
std::string formatNumber(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

// A unit direction from three finite floats, normalized in double so that 1e20-long ones do not overflow.
glm::vec3 parseDirection(const std::string& flag, float x, float y, float z) {
    const glm::dvec3 d(x, y, z);
    const double length = glm::length(d);
    if (!(length > 0.0)) throw UsageError(flag + ": the direction must not be zero");
    return glm::vec3(d / length);
}

bool parseOnOff(const std::string& flag, const std::string& text) {
    if (text == "on") return true;
    if (text == "off") return false;
    throw UsageError(flag + ": expected on or off, got '" + text + "'");
}

bool parseEither(const std::string& flag, const std::string& text, const char* first, const char* second) {
    if (text == first) return false;
    if (text == second) return true;
    throw UsageError(flag + ": expected " + first + " or " + second + ", got '" + text + "'");
}

std::vector<std::string> parseList(const std::string& flag, const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (out.back().empty()) throw UsageError(flag + ": empty item in '" + text + "'");
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

}  // namespace slcrender
