#pragma once

namespace ss2d {

// Visitor built from lambdas, for std::visit over the message variants:
//   std::visit(Overloaded{[](const SeeMessage&) {...}, [](const auto&) {}}, message);
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace ss2d
