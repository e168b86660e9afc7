#include "core/quantile.hpp"

#include <algorithm>
#include <cmath>

namespace glint {

double median(std::vector<double> values) {
    return medianInPlace(values);
}

double medianInPlace(std::vector<double>& values) {
    if (values.empty())
        return std::nan("");
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    if (values.size() % 2)
        return *middle;
    // nth_element leaves the lower half before `middle`: its largest is the other middle value.
    return 0.5 * (*std::max_element(values.begin(), middle) + *middle);
}

double quantile(std::vector<double> values, double q) {
    if (values.empty())
        return std::nan("");
    std::sort(values.begin(), values.end());
    const double position = std::clamp(q, 0.0, 1.0) * double(values.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - double(below)) * (values[above] - values[below]);
}

} // namespace glint
