#include "ShaderIncludes.h"

#include <set>
#include <sstream>

namespace pss
{

namespace
{

void Expand(const std::string& source,
  const std::function<const char*(const std::string&)>& find, std::set<std::string>& included,
  std::string& out)
{
  std::istringstream lines(source);
  std::string line;
  const std::string directive = "#include \"";
  while (std::getline(lines, line))
  {
    const size_t at = line.find_first_not_of(" \t");
    const size_t end = at == std::string::npos ? at : line.find('"', at + directive.size());
    if (at == std::string::npos || line.compare(at, directive.size(), directive) != 0 ||
      end == std::string::npos)
    {
      out += line + "\n";
      continue;
    }
    const std::string name = line.substr(at + directive.size(), end - at - directive.size());
    if (!included.insert(name).second)
    {
      continue;
    }
    const char* text = find(name);
    if (!text)
    {
      out += "#error pss: no shader file named \"" + name + "\"\n";
      continue;
    }
    Expand(text, find, included, out);
  }
}

} // namespace

std::string ExpandIncludes(
  const std::string& source, const std::function<const char*(const std::string& name)>& find)
{
  std::set<std::string> included;
  std::string out;
  Expand(source, find, included, out);
  return out;
}

} // namespace pss
