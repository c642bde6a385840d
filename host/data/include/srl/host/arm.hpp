// SPDX-License-Identifier: MIT
// The two simulated arms and the three data-set shapes (docs/DATASETS.md), listed in datasets.def.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace srl::host {

// The arms and shapes of datasets.def, in its order.
enum class Arm {
#define SRL_ARM(id, name) id,
#include "datasets.def"
};
// Inputs x targets: 3x3 = position -> 3 joints, 6x3 = pose -> 3 joints, 6x6 = pose -> 6 joints.
enum class Shape {
#define SRL_SHAPE(in, hidden, out) s##in##x##out,
#include "datasets.def"
};

inline constexpr Arm all_arms[] = {
#define SRL_ARM(id, name) Arm::id,
#include "datasets.def"
};
inline constexpr Shape all_shapes[] = {
#define SRL_SHAPE(in, hidden, out) Shape::s##in##x##out,
#include "datasets.def"
};

// "puma" / "stanford" and "3x3" / "6x3" / "6x6".
std::string_view to_string(Arm arm) noexcept;
std::string_view to_string(Shape shape) noexcept;
// "PUMA" / "Stanford": tables and figures.
std::string_view display_name(Arm arm) noexcept;

// Parse the names above (exact, lower case). On an unknown name, returns nullopt and, when
// `error` is given, stores a message naming the bad value and the accepted ones.
std::optional<Arm> parse_arm(std::string_view name, std::string* error = nullptr);
std::optional<Shape> parse_shape(std::string_view name, std::string* error = nullptr);

// 3 or 6: inline, as Dataset's accessors call them for every row.
constexpr std::size_t input_count(Shape shape) noexcept {
    switch (shape) {
#define SRL_SHAPE(in, hidden, out) \
    case Shape::s##in##x##out: return in;
#include "datasets.def"
    }
    return 0;
}
constexpr std::size_t target_count(Shape shape) noexcept {
    switch (shape) {
#define SRL_SHAPE(in, hidden, out) \
    case Shape::s##in##x##out: return out;
#include "datasets.def"
    }
    return 0;
}

// Column names: inputs x,y,z[,roll,pitch,yaw]; targets t1,t2,t3 (PUMA) or t1,t2,d3
// (Stanford), followed by t4,t5,t6 for 6x6.
std::vector<std::string_view> input_names(Shape shape);
std::vector<std::string_view> target_names(Arm arm, Shape shape);
std::vector<std::string_view> column_names(Arm arm, Shape shape);  // inputs then targets

}  // namespace srl::host
