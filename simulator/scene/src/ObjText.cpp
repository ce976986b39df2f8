#include "ObjText.h"

#include "trax/scene/SceneError.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

namespace trax::scene::detail {
namespace {

namespace fs = std::filesystem;

using Tokens = std::vector<std::string_view>;

// Reads a whole file, then hands out its lines as tokens (comments removed),
// remembering the line number for error messages. Tokens point into the buffer:
// no copies per line.
class LineReader {
public:
  explicit LineReader(const fs::path &file) : file_(file) {
    std::ifstream in(file, std::ios::binary);
    std::error_code error;
    auto size = fs::file_size(file, error);
    // The error_code forms: a name the file system rejects (too long) is an unreadable file,
    // not a std::filesystem_error (the loaders throw SceneError only).
    std::error_code kindError;
    if (fs::is_directory(file, kindError) || !in || error)
      throw SceneError(file, 0, "cannot open file");
    text_.resize(size);
    if (!in.read(text_.data(), static_cast<std::streamsize>(size)))
      throw SceneError(file, 0, "cannot read file");
  }
  bool next(Tokens &tokens) {
    tokens.clear();
    if (at_ >= text_.size())
      return false;
    ++line_;
    bool inComment = false;
    while (at_ < text_.size()) {
      char c = text_[at_];
      if (c == '\n') {
        ++at_;
        break;
      }
      // A backslash at the end of a line continues it (OBJ allows it).
      if (c == '\\' && (at_ + 1 == text_.size() || text_[at_ + 1] == '\n' ||
                        (text_[at_ + 1] == '\r' && at_ + 2 < text_.size() &&
                         text_[at_ + 2] == '\n'))) {
        at_ += text_[at_ + 1] == '\r' ? 3 : 2;
        ++line_;
        continue;
      }
      if (c == '#')
        inComment = true;
      if (inComment || c == ' ' || c == '\t' || c == '\r' || c == '\f' ||
          c == '\v') {
        ++at_;
        continue;
      }
      size_t begin = at_;
      while (at_ < text_.size() && !std::strchr(" \t\r\n\f\v#", text_[at_]) &&
             text_[at_] != 0)
        ++at_;
      if (at_ == begin) { // a NUL byte: binary garbage
        ++at_;
        fail("unexpected NUL byte");
      }
      tokens.emplace_back(text_.data() + begin, at_ - begin);
    }
    return true;
  }
  [[noreturn]] void fail(const std::string &what) const {
    throw SceneError(file_, line_, what);
  }
  const fs::path &file() const { return file_; }

private:
  fs::path file_;
  std::string text_;
  size_t at_ = 0;
  int line_ = 0;
};

std::string str(std::string_view s) { return std::string(s); }

float parseNumber(const LineReader &reader, std::string_view token) {
  std::string_view digits = token;
  if (!digits.empty() && digits[0] == '+')
    digits.remove_prefix(1);
  float value = 0;
  auto [end, error] =
      std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range)
    reader.fail("'" + str(token) + "' is not a finite number");
  if (error != std::errc() || end != digits.data() + digits.size())
    reader.fail("'" + str(token) + "' is not a number");
  if (!std::isfinite(value))
    reader.fail("'" + str(token) + "' is not a finite number");
  return value;
}

void expectNumbers(const LineReader &reader, const Tokens &tokens, size_t least,
                   size_t most) {
  size_t count = tokens.size() - 1;
  if (count < least || count > most) {
    std::string expected =
        least == most ? std::to_string(least)
                      : std::to_string(least) + " to " + std::to_string(most);
    reader.fail("'" + str(tokens[0]) + "' takes " + expected +
                " numbers, found " + std::to_string(count));
  }
  for (size_t i = 1; i < tokens.size(); ++i)
    parseNumber(reader, tokens[i]);
}

// Resolves an OBJ index (1-based, or negative = relative to the end) against
// `count` elements defined so far.
int32_t resolveIndex(const LineReader &reader, std::string_view text,
                     size_t count, const char *what) {
  long index = 0;
  auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), index);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    reader.fail("bad " + std::string(what) + " index '" + str(text) + "'");
  long resolved = index < 0 ? static_cast<long>(count) + index : index - 1;
  if (index == 0 || resolved < 0 || resolved >= static_cast<long>(count))
    reader.fail(std::string(what) + " index " + str(text) +
                " is out of range (" + std::to_string(count) +
                " defined so far)");
  return static_cast<int32_t>(resolved);
}

glm::vec3 parseVector(const LineReader &reader, const Tokens &tokens) {
  glm::vec3 v(0.0f);
  for (size_t i = 1; i < tokens.size() && i <= 3; ++i)
    v[i - 1] = parseNumber(reader, tokens[i]);
  return v;
}

fs::path resolveRelative(const fs::path &baseFile, std::string_view view) {
  std::string name(view);
  std::replace(name.begin(), name.end(), '\\', '/');
  fs::path path(name);
  return path.is_absolute() ? path : baseFile.parent_path() / path;
}

const std::set<std::string> &mtlColourKeywords() {
  static const std::set<std::string> k = {"Ka", "Kd", "Ks", "Ke", "Tf"};
  return k;
}
const std::set<std::string> &mtlScalarKeywords() {
  static const std::set<std::string> k = {
      "Ns", "Ni", "d",   "Tr",    "Pr",     "Pm",
      "Ps", "Pc", "Pcr", "aniso", "anisor", "sharpness"};
  return k;
}
const std::set<std::string> &mtlMapKeywords() {
  static const std::set<std::string> k = {
      "map_Ka", "map_Kd",   "map_Ks", "map_Ns", "map_d",   "map_bump",
      "bump",   "map_Bump", "disp",   "decal",  "refl",    "map_Ke",
      "map_Pr", "map_Pm",   "map_Ps", "norm",   "map_disp"};
  return k;
}

} // namespace

MtlSummary validateMtl(const fs::path &file) {
  LineReader reader(file);
  MtlSummary summary;
  bool inMaterial = false;
  for (Tokens t; reader.next(t);) {
    if (t.empty())
      continue;
    std::string_view key = t[0];
    if (key == "newmtl") {
      if (t.size() < 2)
        reader.fail("'newmtl' needs a material name");
      summary.materialNames.push_back(str(t[1]));
      inMaterial = true;
      continue;
    }
    bool known = mtlColourKeywords().count(str(key)) ||
                 mtlScalarKeywords().count(str(key)) ||
                 mtlMapKeywords().count(str(key)) || key == "illum";
    if (!known)
      reader.fail("unknown keyword '" + str(key) + "'");
    if (!inMaterial)
      reader.fail("'" + str(key) + "' before any 'newmtl'");
    if (mtlColourKeywords().count(str(key))) {
      if (t.size() > 1 && (t[1] == "spectral" || t[1] == "xyz"))
        reader.fail("'" + str(key) + " " + str(t[1]) +
                    "' colours are not supported");
      expectNumbers(reader, t, key == "Tf" ? 1 : 3, 3);
    } else if (mtlScalarKeywords().count(str(key))) {
      expectNumbers(reader, t, 1, 1);
    } else if (key == "illum") {
      expectNumbers(reader, t, 1, 1);
      float illum = parseNumber(reader, t[1]);
      if (illum != std::floor(illum) || illum < 0 || illum > 10)
        reader.fail("'illum' takes an integer 0..10, found '" + str(t[1]) +
                    "'");
    } else { // a texture map: options, then the file name last
      if (t.size() < 2)
        reader.fail("'" + str(key) + "' needs a file name");
      if (key == "map_Ka" || key == "map_Kd" || key == "map_Ks") {
        fs::path image = resolveRelative(file, t.back());
        std::error_code error;
        if (!fs::is_regular_file(image, error))
          reader.fail("texture file '" + image.string() + "' does not exist");
        summary.textureFiles.push_back(image);
      }
    }
  }
  return summary;
}

ObjText parseObj(const fs::path &file) {
  LineReader reader(file);
  ObjText obj;
  int32_t material = 0; // simtrax: faces before any usemtl use material 0
  for (Tokens t; reader.next(t);) {
    if (t.empty())
      continue;
    std::string_view key = t[0];
    if (key == "v") {
      expectNumbers(reader, t, 3, 4); // x y z [w]
      obj.positions.push_back(parseVector(reader, t));
    } else if (key == "vt") {
      expectNumbers(reader, t, 1, 3);
      obj.texCoords.push_back(parseVector(reader, t));
    } else if (key == "vn") {
      expectNumbers(reader, t, 3, 3);
      obj.normals.push_back(parseVector(reader, t));
    } else if (key == "f") {
      if (t.size() < 4)
        reader.fail("a face needs at least 3 vertices, found " +
                    std::to_string(t.size() - 1));
      ObjFace face{static_cast<uint32_t>(obj.corners.size()),
                   static_cast<uint32_t>(t.size() - 1), material};
      for (size_t i = 1; i < t.size(); ++i) {
        std::string_view ref = t[i];
        ObjCorner corner;
        size_t slash1 = ref.find('/');
        corner.position = resolveIndex(reader, ref.substr(0, slash1),
                                       obj.positions.size(), "vertex");
        if (slash1 != std::string::npos) {
          size_t slash2 = ref.find('/', slash1 + 1);
          std::string_view tex = ref.substr(
              slash1 + 1, slash2 == std::string::npos ? std::string::npos
                                                      : slash2 - slash1 - 1);
          if (!tex.empty())
            corner.texCoord = resolveIndex(reader, tex, obj.texCoords.size(),
                                           "texture coordinate");
          else if (slash2 == std::string::npos)
            reader.fail("bad face vertex '" + str(ref) + "'");
          if (slash2 != std::string::npos)
            corner.normal = resolveIndex(reader, ref.substr(slash2 + 1),
                                         obj.normals.size(), "normal");
        }
        obj.corners.push_back(corner);
      }
      obj.faces.push_back(face);
    } else if (key == "usemtl") {
      if (t.size() < 2)
        reader.fail("'usemtl' needs a material name");
      auto found =
          std::find(obj.materialNames.begin(), obj.materialNames.end(), t[1]);
      // An unknown name gets the grey default material, which simtrax appends
      // after all the others; its index is known only at the end.
      material = found == obj.materialNames.end()
                     ? -1
                     : static_cast<int32_t>(found - obj.materialNames.begin());
    } else if (key == "mtllib") {
      if (t.size() < 2)
        reader.fail("'mtllib' needs a file name");
      for (size_t i = 1; i < t.size(); ++i) {
        fs::path mtl = resolveRelative(file, t[i]);
        std::error_code error;
        if (!fs::is_regular_file(mtl, error))
          reader.fail("material file '" + mtl.string() + "' does not exist");
        MtlSummary mtlSummary = validateMtl(mtl);
        obj.mtlFiles.push_back(mtl);
        obj.materialNames.insert(obj.materialNames.end(),
                                 mtlSummary.materialNames.begin(),
                                 mtlSummary.materialNames.end());
      }
    } else if (key == "g" || key == "o" || key == "s" || key == "l" ||
               key == "p") {
      // groups, objects, smoothing groups, lines and points carry no triangles
    } else {
      reader.fail("unknown keyword '" + str(key) + "'");
    }
  }
  for (ObjFace &face : obj.faces)
    if (face.material < 0)
      face.material = static_cast<int32_t>(obj.materialNames.size());
  return obj;
}

} // namespace trax::scene::detail
