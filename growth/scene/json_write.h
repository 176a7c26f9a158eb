// Private to sylva_scene: the pieces of JSON the writers share (the saver, the edit-script writer and
// the growth parameters' writer), in the form the saver has always written them.
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

#include <array>

namespace scene::detail {

using OrderedJson = nlohmann::ordered_json; // keys in the order written

// A single number when min == max, else [min, max].
template <class T>
OrderedJson minMaxJson(const MinMax<T>& r)
{
    return r.min == r.max ? OrderedJson(r.min) : OrderedJson::array({r.min, r.max});
}

template <size_t N>
OrderedJson vecJson(const std::array<double, N>& v)
{
    OrderedJson a = OrderedJson::array();
    for (double x : v)
        a.push_back(x);
    return a;
}

} // namespace scene::detail
