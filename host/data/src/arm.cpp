// SPDX-License-Identifier: MIT
#include <srl/host/arm.hpp>

#include <cstddef>
#include <string>

namespace srl::host {

std::string_view to_string(Arm arm) noexcept {
    switch (arm) {
#define SRL_ARM(id, name) \
    case Arm::id: return #id;
#include <srl/host/datasets.def>
    }
    return "?";
}

std::string_view display_name(Arm arm) noexcept {
    switch (arm) {
#define SRL_ARM(id, name) \
    case Arm::id: return name;
#include <srl/host/datasets.def>
    }
    return "?";
}

std::string_view to_string(Shape shape) noexcept {
    switch (shape) {
#define SRL_SHAPE(in, hidden, out) \
    case Shape::s##in##x##out: return #in "x" #out;
#include <srl/host/datasets.def>
    }
    return "?";
}

namespace {

// 'a', 'b' or 'c'
template <class E, std::size_t N> std::string one_of(const E (&all)[N]) {
    std::string s;
    for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) s += i + 1 == N ? " or " : ", ";
        s += "'" + std::string(to_string(all[i])) + "'";
    }
    return s;
}

}  // namespace

std::optional<Arm> parse_arm(std::string_view name, std::string* error) {
    for (Arm a : all_arms) {
        if (name == to_string(a)) return a;
    }
    if (error) *error = "unknown arm '" + std::string(name) + "' (expected " + one_of(all_arms) + ")";
    return std::nullopt;
}

std::optional<Shape> parse_shape(std::string_view name, std::string* error) {
    for (Shape s : all_shapes) {
        if (name == to_string(s)) return s;
    }
    if (error) *error = "unknown shape '" + std::string(name) + "' (expected " + one_of(all_shapes) + ")";
    return std::nullopt;
}

std::vector<std::string_view> input_names(Shape shape) {
    if (shape == Shape::s3x3) return {"x", "y", "z"};
    return {"x", "y", "z", "roll", "pitch", "yaw"};
}

std::vector<std::string_view> target_names(Arm arm, Shape shape) {
    std::vector<std::string_view> names{"t1", "t2", arm == Arm::puma ? "t3" : "d3"};
    if (shape == Shape::s6x6) {
        names.insert(names.end(), {"t4", "t5", "t6"});
    }
    return names;
}

std::vector<std::string_view> column_names(Arm arm, Shape shape) {
    std::vector<std::string_view> names = input_names(shape);
    const std::vector<std::string_view> t = target_names(arm, shape);
    names.insert(names.end(), t.begin(), t.end());
    return names;
}

}  // namespace srl::host
