#include "trax/Format.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace trax {
namespace {

struct Spec {
  std::string flags;
  int width = -1;     // -1: none
  int precision = -1; // -1: none
  char conversion = 0;
};

// Builds a C format for one conversion; snprintf does the digit work, so the
// output is exactly C's (glibc's) for the same value.
std::string cFormat(const Spec &spec, const char *length, char conversion) {
  std::string f = "%" + spec.flags;
  if (spec.width >= 0)
    f += std::to_string(spec.width);
  if (spec.precision >= 0)
    f += "." + std::to_string(spec.precision);
  f += length;
  f += conversion;
  return f;
}

template <typename T> std::string cPrint(const std::string &fmt, T value) {
  int n = std::snprintf(nullptr, 0, fmt.c_str(), value);
  if (n < 0)
    throw FormatError("cannot format '" + fmt + "'");
  std::string out(static_cast<size_t>(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), fmt.c_str(), value);
  out.resize(static_cast<size_t>(n));
  return out;
}

std::string pad(std::string text, const Spec &spec) {
  if (spec.width < 0 || text.size() >= static_cast<size_t>(spec.width))
    return text;
  std::string fill(static_cast<size_t>(spec.width) - text.size(), ' ');
  return spec.flags.find('-') != std::string::npos ? text + fill : fill + text;
}

// Widths and precisions above this are refused: they only make the output huge.
constexpr int MaxWidth = 4096;

} // namespace

std::string formatPrint(std::string_view format, const WordReader &words,
                        const StringReader &strings) {
  std::string out;
  uint32_t next = 0;
  for (size_t i = 0; i < format.size(); ++i) {
    char c = format[i];
    if (c != '%') {
      out += c;
      continue;
    }
    size_t start = i++;
    auto where = [&] {
      return " in conversion at offset " + std::to_string(start);
    };
    Spec spec;
    while (i < format.size() &&
           std::string_view("-+ #0").find(format[i]) != std::string_view::npos)
      spec.flags += format[i++];
    auto number = [&](int &field, bool allowStar) {
      if (allowStar && i < format.size() && format[i] == '*') {
        field = static_cast<int32_t>(words(next++));
        ++i;
        return true;
      }
      if (i >= format.size() || format[i] < '0' || format[i] > '9')
        return false;
      long v = 0;
      while (i < format.size() && format[i] >= '0' && format[i] <= '9') {
        v = v * 10 + (format[i++] - '0');
        if (v > MaxWidth)
          throw FormatError("width or precision above " +
                            std::to_string(MaxWidth) + where());
      }
      field = static_cast<int>(v);
      return true;
    };
    number(spec.width, true);
    if (spec.width < -MaxWidth || spec.width > MaxWidth)
      throw FormatError("width above " + std::to_string(MaxWidth) + where());
    if (spec.width < 0 &&
        spec.width != -1) { // C: a negative `*` width means left-justify
      spec.flags += '-';
      spec.width = -spec.width;
    }
    if (i < format.size() && format[i] == '.') {
      ++i;
      spec.precision = 0;
      number(spec.precision, true);
      if (spec.precision > MaxWidth)
        throw FormatError("precision above " + std::to_string(MaxWidth) +
                          where());
      if (spec.precision < 0) // C: a negative `*` precision is as if omitted
        spec.precision = -1;
    }
    while (i < format.size() &&
           std::string_view("hlztj").find(format[i]) != std::string_view::npos)
      ++i;
    if (i >= format.size())
      throw FormatError("format ends inside a conversion" + where());
    spec.conversion = format[i];
    switch (spec.conversion) {
    case '%':
      out += '%';
      break;
    case 'd':
    case 'i':
      out +=
          cPrint(cFormat(spec, "", 'd'), static_cast<int32_t>(words(next++)));
      break;
    case 'u':
    case 'x':
    case 'X':
    case 'o':
      out += cPrint(cFormat(spec, "", spec.conversion),
                    static_cast<unsigned>(words(next++)));
      break;
    case 'c': {
      char ch = static_cast<char>(words(next++) & 0xff);
      out += pad(std::string(1, ch), spec);
      break;
    }
    case 's': {
      std::string s = strings(words(next++));
      if (spec.precision >= 0 && s.size() > static_cast<size_t>(spec.precision))
        s.resize(static_cast<size_t>(spec.precision));
      out += pad(std::move(s), spec);
      break;
    }
    case 'p': {
      Spec hex = spec;
      hex.flags.clear();
      hex.width = -1;
      hex.precision = 8;
      out += pad("0x" + cPrint(cFormat(hex, "", 'x'),
                               static_cast<unsigned>(words(next++))),
                 spec);
      break;
    }
    case 'f':
    case 'F':
    case 'e':
    case 'E':
    case 'g':
    case 'G':
    case 'a':
    case 'A': {
      float f = std::bit_cast<float>(words(next++));
      out += cPrint(cFormat(spec, "", spec.conversion), static_cast<double>(f));
      break;
    }
    default:
      throw FormatError(std::string("unknown conversion '%") + spec.conversion +
                        "'" + where());
    }
  }
  return out;
}

std::string formatPrintInt(int32_t value) {
  return std::to_string(value) + "\n";
}

std::string formatPrintFloat(float value) {
  if (std::isnan(value))
    return "nan\n";
  if (std::isinf(value))
    return value < 0 ? "-inf\n" : "inf\n";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr) + "\n";
}

} // namespace trax
