#include "pssRenderFlags.h"

#include <algorithm>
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

Flags::Flags(int argc, char* argv[])
{
  static const std::vector<std::string> valued = { "--scene", "--size", "--camera-position",
    "--camera-focal-point", "--camera-view-up", "--camera-view-angle", "--clipping-range",
    "--light-direction", "--light-intensity", "--light-color", "--extinction", "--optical-depth",
    "--albedo", "--anisotropy", "--max-distance", "--scattering-scale", "--method",
    "--coefficients", "--shadow-map", "--precision", "--regions", "--steps", "--output",
    "--frames", "--rectification", "--rectified-map", "--preset", "--scene-scale", "--light-type",
    "--light-position", "--light-focal-point", "--light-cone-angle", "--light-exponent",
    "--light-attenuation", "--light-texture", "--light-texture-width", "--grid", "--iso",
    "--volume-shadow-threshold", "--epipole-disc", "--epipole-steps", "--depth-offset",
    "--max-pieces", "--quality", "--image-sample-distance", "--volume-shadows",
    "--volume-opacity", "--up", "--floor", "--height-fog", "--medium", "--medium-array",
    "--medium-scale" };
  static const std::vector<std::string> switches = { "--no-ringing-suppression",
    "--ringing-suppression", "--no-lanczos", "--scattering-only", "--timing", "--help",
    "--no-shadows", "--parallel-projection", "--volume", "--hierarchy-steps", "--no-timed-choice" };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool isValued = std::find(valued.begin(), valued.end(), a) != valued.end();
    if (std::find(switches.begin(), switches.end(), a) != switches.end())
    {
      this->Values[a] = "1";
    }
    else if (a == "--add-light" || isValued)
    {
      if (i + 1 >= argc)
      {
        throw BadFlag(a + ": missing value");
      }
      if (a == "--add-light")
      {
        this->Added.push_back(argv[++i]);
      }
      else
      {
        this->Values[a] = argv[++i];
      }
    }
    else
    {
      throw BadFlag(a + ": unknown flag (see --help)");
    }
  }
}

std::string Flags::Get(const std::string& flag, const std::string& fallback) const
{
  const auto it = this->Values.find(flag);
  return it == this->Values.end() ? fallback : it->second;
}

std::vector<double> Flags::Numbers(const std::string& flag, size_t count, char sep) const
{
  return render::Numbers(flag, this->Get(flag), count, sep);
}

int Flags::Int(const std::string& flag) const
{
  return Integer(flag, this->Get(flag));
}

int Flags::Choice(const std::string& flag, std::initializer_list<const char*> names) const
{
  const std::string value = this->Get(flag);
  int i = 0;
  std::string expected;
  for (const char* name : names)
  {
    if (value == name)
    {
      return i;
    }
    ++i;
    expected += std::string(expected.empty() ? "" : ", ") + name;
  }
  throw BadFlag(flag + " " + value + ": expected " + expected);
}

void Flags::OnlyFor(
  std::initializer_list<const char*> flags, bool allowed, const std::string& what) const
{
  for (const char* f : flags)
  {
    if (this->Has(f) && !allowed)
    {
      throw BadFlag(std::string(f) + ": only for " + what);
    }
  }
}

} // namespace render
} // namespace pss
