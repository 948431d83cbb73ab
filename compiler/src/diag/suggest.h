#pragma once
// Did-you-mean: the closest candidate by edit distance, when it is close enough to be a typo.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stylc {

std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace stylc
