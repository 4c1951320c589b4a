// The shaders' includes (ShaderIncludes.h): expanded in place, each file once, unknown names
// reported to the compiler.
#include "ShaderIncludes.h"

#include <gtest/gtest.h>

#include <map>

namespace
{
const std::map<std::string, const char*> Files = {
  { "common.glsl", "float common() { return 1.0; }\n" },
  { "light.glsl", "#include \"common.glsl\"\nfloat light() { return common(); }\n" },
  { "march.glsl", "  #include \"common.glsl\"\n#include \"light.glsl\"\nfloat march();\n" },
  { "loop.glsl", "#include \"loop.glsl\"\nfloat loop();\n" },
};

const char* Find(const std::string& name)
{
  const auto it = Files.find(name);
  return it == Files.end() ? nullptr : it->second;
}
} // namespace

TEST(ShaderIncludes, ExpandsInPlaceEachFileOnce)
{
  const std::string out = pss::ExpandIncludes(
    "#define A 1\n#include \"march.glsl\"\n#include \"light.glsl\"\nvoid main() {}\n", Find);
  EXPECT_EQ(out,
    "#define A 1\n"
    "float common() { return 1.0; }\n"
    "float light() { return common(); }\n"
    "float march();\n"
    "void main() {}\n");
}

TEST(ShaderIncludes, AFileIncludingItselfComesInOnce)
{
  EXPECT_EQ(pss::ExpandIncludes("#include \"loop.glsl\"\n", Find), "float loop();\n");
}

TEST(ShaderIncludes, AnUnknownFileIsACompileError)
{
  const std::string out = pss::ExpandIncludes("#include \"nowhere.glsl\"\nvoid main() {}\n", Find);
  EXPECT_EQ(out, "#error pss: no shader file named \"nowhere.glsl\"\nvoid main() {}\n");
}

TEST(ShaderIncludes, OtherLinesStayAsTheyAre)
{
  const std::string text = "// #include \"common.glsl\" in a comment\n#include <x>\nfloat f;\n";
  EXPECT_EQ(pss::ExpandIncludes(text, Find), text);
}
