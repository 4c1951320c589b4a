// pss-render's flags: the error they raise and the parsers of their values.
#ifndef pssRenderFlags_h
#define pssRenderFlags_h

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

} // namespace render
} // namespace pss

#endif
