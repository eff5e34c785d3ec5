#pragma once
// Port handles: a block class names each of its ports once, as a constant beside describe(),
// and process() reads and writes the ports through these constants.
//
//   class Blend : public inet::Block {
//     static constexpr inet::In kA{0, "a"}, kB{1, "b"};
//     static constexpr inet::Out kImage{0, "image"};
//    public:
//     static inet::BlockInfo describe() {
//       return inet::BlockInfo("Arithmetic/Blend", "Average of two images.")
//           .in(kA, inet::type::Image, "First image")
//           .in(kB, inet::type::Image, "Second image")
//           .out(kImage, inet::type::Image, "(a + b) / 2");
//     }
//     void process(inet::ProcessContext& c) override {
//       cv::Mat o;
//       cv::addWeighted(c.in<cv::Mat>(kA), 0.5, c.in<cv::Mat>(kB), 0.5, 0, o);
//       c.out(kImage, o);
//     }
//   };
//
// The number in a handle is its place among the block's inputs (outputs); describe() checks it:
// a handle declared at another place, or twice, keeps the block from being registered, with a
// message that names the block and the port. A handle converts to that number, so the helpers
// that take a port's index (requireImage(ctx, kA), ...) take handles too.
//
// Repeated inputs (one port per view, per column, per cloud) are a group: `name`0 .. `name`N-1,
// where N is the value of an integer parameter of the block. Groups come after the fixed inputs,
// in the order they are declared; the number in a group's handle is that order.
//
//   static constexpr inet::InGroup kViews{0, "view"};
//   ... .repeatedIn(kViews, inet::type::Image, "View {}", "views")
//       .param(inet::ParamSpec::integer("views", 3, 1, 100).withDoc("Number of views"));
//   for (int k = 0; k < c.count(kViews); ++k) if (c.has(kViews[k])) use(c.in<cv::Mat>(kViews[k]));

namespace inet {

/// An input port of a block class: its place among the inputs and its name.
struct In {
  int index;
  const char* name;
  constexpr operator int() const { return index; }
};

/// An output port of a block class: its place among the outputs and its name.
struct Out {
  int index;
  const char* name;
  constexpr operator int() const { return index; }
};

/// A group of repeated inputs `name`0 .. `name`N-1 (N: the value of the group's count parameter).
struct InGroup {
  /// One member of the group: the k-th port.
  struct Item {
    int group;
    int k;
  };
  int order;  ///< the group's place among the block's groups
  const char* name;
  constexpr Item operator[](int k) const { return {order, k}; }
};

}  // namespace inet
