// pss-render's flags: the command line, the error they raise and the parsers of their values.
#ifndef pssRenderFlags_h
#define pssRenderFlags_h

#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pss
{
namespace render
{

/// A flag or value pss-render refuses; its message names the flag.
struct BadFlag : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// @p count finite numbers separated by @p sep in @p text, the value of @p flag.
std::vector<double> Numbers(const std::string& flag, const std::string& text, size_t count, char sep = ',');
/// An integer of at most 1e9 in magnitude.
int Integer(const std::string& flag, const std::string& text);
bool EndsWith(const std::string& s, const std::string& suffix);

/// The command line: each flag's value ("1" for a switch) and the repeatable --add-light's.
class Flags
{
public:
  /// Parses @p argv; BadFlag for a flag pss-render does not have or a missing value.
  Flags(int argc, char* argv[]);
  bool Has(const std::string& flag) const { return this->Values.count(flag) > 0; }
  /// The value given, or @p fallback.
  std::string Get(const std::string& flag, const std::string& fallback = std::string()) const;
  ///@{
  /// The value as @p count numbers, one number or an integer (Numbers, Integer).
  std::vector<double> Numbers(const std::string& flag, size_t count, char sep = ',') const;
  double Number(const std::string& flag) const { return this->Numbers(flag, 1)[0]; }
  int Int(const std::string& flag) const;
  ///@}
  /// The index of the value in @p names; BadFlag listing them otherwise.
  int Choice(const std::string& flag, std::initializer_list<const char*> names) const;
  /// BadFlag naming @p what (the methods they are for) where any of @p flags is given and
  /// not @p allowed.
  void OnlyFor(std::initializer_list<const char*> flags, bool allowed, const std::string& what) const;
  /// The --add-light values, in order.
  const std::vector<std::string>& AddedLights() const { return this->Added; }

private:
  std::map<std::string, std::string> Values;
  std::vector<std::string> Added;
};

} // namespace render
} // namespace pss

#endif
