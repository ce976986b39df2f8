#include "ObjText.h"

#include "trax/scene/SceneError.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace trax::scene::detail {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> tokenize(std::string line) {
  if (auto hash = line.find('#'); hash != std::string::npos)
    line.resize(hash);
  std::vector<std::string> tokens;
  std::istringstream in(line);
  for (std::string token; in >> token;)
    tokens.push_back(token);
  return tokens;
}

// Reads a file line by line, remembering where it is for error messages.
class LineReader {
public:
  explicit LineReader(const fs::path &file) : file_(file), in_(file) {
    if (fs::is_directory(file) || !in_)
      throw SceneError(file, 0, "cannot open file");
  }
  bool next(std::vector<std::string> &tokens) {
    std::string line;
    if (!std::getline(in_, line))
      return false;
    ++line_;
    // A trailing backslash continues the line (OBJ allows it).
    while (!line.empty() && line.back() == '\\') {
      line.pop_back();
      std::string more;
      if (!std::getline(in_, more))
        break;
      ++line_;
      line += " " + more;
    }
    tokens = tokenize(line);
    return true;
  }
  [[noreturn]] void fail(const std::string &what) const { throw SceneError(file_, line_, what); }
  const fs::path &file() const { return file_; }

private:
  fs::path file_;
  std::ifstream in_;
  int line_ = 0;
};

float parseNumber(const LineReader &reader, const std::string &token) {
  errno = 0;
  char *end = nullptr;
  float value = std::strtof(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0')
    reader.fail("'" + token + "' is not a number");
  if (!std::isfinite(value))
    reader.fail("'" + token + "' is not a finite number");
  return value;
}

void expectNumbers(const LineReader &reader, const std::vector<std::string> &tokens,
                   size_t least, size_t most) {
  size_t count = tokens.size() - 1;
  if (count < least || count > most) {
    std::string expected = least == most ? std::to_string(least)
                                         : std::to_string(least) + " to " + std::to_string(most);
    reader.fail("'" + tokens[0] + "' takes " + expected + " numbers, found " +
                std::to_string(count));
  }
  for (size_t i = 1; i < tokens.size(); ++i)
    parseNumber(reader, tokens[i]);
}

// Resolves an OBJ index (1-based, or negative = relative to the end) against `count`
// elements defined so far.
int32_t resolveIndex(const LineReader &reader, const std::string &text, size_t count,
                     const char *what) {
  char *end = nullptr;
  errno = 0;
  long index = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    reader.fail("bad " + std::string(what) + " index '" + text + "'");
  long resolved = index < 0 ? static_cast<long>(count) + index : index - 1;
  if (index == 0 || resolved < 0 || resolved >= static_cast<long>(count))
    reader.fail(std::string(what) + " index " + text + " is out of range (" +
                std::to_string(count) + " defined so far)");
  return static_cast<int32_t>(resolved);
}

glm::vec3 parseVector(const LineReader &reader, const std::vector<std::string> &tokens) {
  glm::vec3 v(0.0f);
  for (size_t i = 1; i < tokens.size() && i <= 3; ++i)
    v[i - 1] = parseNumber(reader, tokens[i]);
  return v;
}

fs::path resolveRelative(const fs::path &baseFile, std::string name) {
  std::replace(name.begin(), name.end(), '\\', '/');
  fs::path path(name);
  return path.is_absolute() ? path : baseFile.parent_path() / path;
}

const std::set<std::string> &mtlColourKeywords() {
  static const std::set<std::string> k = {"Ka", "Kd", "Ks", "Ke", "Tf"};
  return k;
}
const std::set<std::string> &mtlScalarKeywords() {
  static const std::set<std::string> k = {"Ns", "Ni", "d",  "Tr", "Pr",     "Pm",
                                          "Ps", "Pc", "Pcr", "aniso", "anisor", "sharpness"};
  return k;
}
const std::set<std::string> &mtlMapKeywords() {
  static const std::set<std::string> k = {"map_Ka",   "map_Kd", "map_Ks", "map_Ns", "map_d",
                                          "map_bump", "bump",   "map_Bump", "disp", "decal",
                                          "refl",     "map_Ke", "map_Pr", "map_Pm", "map_Ps",
                                          "norm",     "map_disp"};
  return k;
}

} // namespace

MtlSummary validateMtl(const fs::path &file) {
  LineReader reader(file);
  MtlSummary summary;
  bool inMaterial = false;
  for (std::vector<std::string> t; reader.next(t);) {
    if (t.empty())
      continue;
    const std::string &key = t[0];
    if (key == "newmtl") {
      if (t.size() < 2)
        reader.fail("'newmtl' needs a material name");
      summary.materialNames.push_back(t[1]);
      inMaterial = true;
      continue;
    }
    bool known = mtlColourKeywords().count(key) || mtlScalarKeywords().count(key) ||
                 mtlMapKeywords().count(key) || key == "illum";
    if (!known)
      reader.fail("unknown keyword '" + key + "'");
    if (!inMaterial)
      reader.fail("'" + key + "' before any 'newmtl'");
    if (mtlColourKeywords().count(key)) {
      if (t.size() > 1 && (t[1] == "spectral" || t[1] == "xyz"))
        reader.fail("'" + key + " " + t[1] + "' colours are not supported");
      expectNumbers(reader, t, key == "Tf" ? 1 : 3, 3);
    } else if (mtlScalarKeywords().count(key)) {
      expectNumbers(reader, t, 1, 1);
    } else if (key == "illum") {
      expectNumbers(reader, t, 1, 1);
      float illum = parseNumber(reader, t[1]);
      if (illum != std::floor(illum) || illum < 0 || illum > 10)
        reader.fail("'illum' takes an integer 0..10, found '" + t[1] + "'");
    } else { // a texture map: options, then the file name last
      if (t.size() < 2)
        reader.fail("'" + key + "' needs a file name");
      if (key == "map_Ka" || key == "map_Kd" || key == "map_Ks") {
        fs::path image = resolveRelative(file, t.back());
        if (!fs::is_regular_file(image))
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
  for (std::vector<std::string> t; reader.next(t);) {
    if (t.empty())
      continue;
    const std::string &key = t[0];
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
        reader.fail("a face needs at least 3 vertices, found " + std::to_string(t.size() - 1));
      ObjFace face{static_cast<uint32_t>(obj.corners.size()),
                   static_cast<uint32_t>(t.size() - 1), material};
      for (size_t i = 1; i < t.size(); ++i) {
        const std::string &ref = t[i];
        ObjCorner corner;
        size_t slash1 = ref.find('/');
        corner.position =
            resolveIndex(reader, ref.substr(0, slash1), obj.positions.size(), "vertex");
        if (slash1 != std::string::npos) {
          size_t slash2 = ref.find('/', slash1 + 1);
          std::string tex = ref.substr(slash1 + 1, slash2 == std::string::npos
                                                       ? std::string::npos
                                                       : slash2 - slash1 - 1);
          if (!tex.empty())
            corner.texCoord =
                resolveIndex(reader, tex, obj.texCoords.size(), "texture coordinate");
          else if (slash2 == std::string::npos)
            reader.fail("bad face vertex '" + ref + "'");
          if (slash2 != std::string::npos)
            corner.normal =
                resolveIndex(reader, ref.substr(slash2 + 1), obj.normals.size(), "normal");
        }
        obj.corners.push_back(corner);
      }
      obj.faces.push_back(face);
    } else if (key == "usemtl") {
      if (t.size() < 2)
        reader.fail("'usemtl' needs a material name");
      auto found = std::find(obj.materialNames.begin(), obj.materialNames.end(), t[1]);
      // An unknown name gets the grey default material, which simtrax appends after all
      // the others; its index is known only at the end.
      material = found == obj.materialNames.end()
                     ? -1
                     : static_cast<int32_t>(found - obj.materialNames.begin());
    } else if (key == "mtllib") {
      if (t.size() < 2)
        reader.fail("'mtllib' needs a file name");
      for (size_t i = 1; i < t.size(); ++i) {
        fs::path mtl = resolveRelative(file, t[i]);
        if (!fs::is_regular_file(mtl))
          reader.fail("material file '" + mtl.string() + "' does not exist");
        MtlSummary mtlSummary = validateMtl(mtl);
        obj.mtlFiles.push_back(mtl);
        obj.materialNames.insert(obj.materialNames.end(), mtlSummary.materialNames.begin(),
                                 mtlSummary.materialNames.end());
      }
    } else if (key == "g" || key == "o" || key == "s" || key == "l" || key == "p") {
      // groups, objects, smoothing groups, lines and points carry no triangles
    } else {
      reader.fail("unknown keyword '" + key + "'");
    }
  }
  for (ObjFace &face : obj.faces)
    if (face.material < 0)
      face.material = static_cast<int32_t>(obj.materialNames.size());
  return obj;
}

} // namespace trax::scene::detail
