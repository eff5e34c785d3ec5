#pragma once
// Helpers shared by the blocks of the analysis plug-in, beside the input checks of
// logicnet/Checks.h: the base class that reports OpenCV's errors with the function that
// refused, and the check of the 8-bit images most bgsegm, saliency and img_hash calls take.

#include <initializer_list>
#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"

namespace inet::analysis {

/// A block whose run() calls OpenCV. The blocks check their inputs first, so that a
/// configurator reads what to change; an OpenCV error that still gets through is reported
/// with the function that refused, instead of a bare exception text.
class AnalysisBlock : public Block {
 public:
  void process(ProcessContext& ctx) final;

 protected:
  virtual void run(ProcessContext& ctx) = 0;
};

/// Declares an AnalysisBlock class with the usual static describe() and run(). What follows
/// the name declares the class's port handles (logicnet/Ports.h), private:
///   INET_ANALYSIS_BLOCK(FineGrained, static constexpr In kImage{0, "image"}; ...);
#define INET_ANALYSIS_BLOCK(Name, ...)      \
  class Name : public AnalysisBlock {       \
    __VA_ARGS__                             \
                                            \
   public:                                  \
    static BlockInfo describe();            \
                                            \
   protected:                               \
    void run(ProcessContext& ctx) override; \
  }

/// The image at input `i`, which must be 8-bit with one of `channels` channels: "input
/// 'image' must be 8-bit with 1 or 3 channels (gray or BGR), got 64x64 CV_32FC1".
const cv::Mat& require8Bit(const ProcessContext& ctx, int i, std::initializer_list<int> channels,
                           const std::string& expected);

/// Throws, naming the port, when the image at input `i` has fewer than `minSide` rows or columns.
void requireMinSize(const ProcessContext& ctx, int i, int minSide, const std::string& why);

/// Throws, naming the port, when every value of the image at input `i` is the same.
void requireNotConstant(const ProcessContext& ctx, int i, const std::string& why);

/// "640x480".
std::string sizeText(cv::Size s);

}  // namespace inet::analysis
