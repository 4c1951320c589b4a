#include "pssRenderFlags.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace pss
{
namespace render
{

std::vector<double> Numbers(const std::string& flag, const std::string& text, size_t count, char sep)
{
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, sep))
  {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
    {
      throw BadFlag(flag + " " + text + ": '" + item + "' is not a finite number");
    }
    v.push_back(x);
  }
  if (v.size() != count)
  {
    throw BadFlag(flag + " " + text + ": expected " + std::to_string(count) + " values separated by '" +
      std::string(1, sep) + "'");
  }
  return v;
}

int Integer(const std::string& flag, const std::string& text)
{
  const double x = Numbers(flag, text, 1)[0];
  if (x != std::floor(x) || std::abs(x) > 1e9)
  {
    throw BadFlag(flag + " " + text + ": expected an integer");
  }
  return int(x);
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace render
} // namespace pss
