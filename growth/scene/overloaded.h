// Overloaded{lambdas...}: one callable from several lambdas, for std::visit over a variant.
#pragma once

namespace scene {

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

} // namespace scene
