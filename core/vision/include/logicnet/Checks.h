#pragma once
// Input checks for block authors: each fails with an inet::Error that names the port and what
// it expected, before OpenCV would fail with an assertion text.
//
//   const cv::Mat& img = inet::requireImage(ctx, 0);          // non-empty
//   inet::requireDepth(ctx, 0, {CV_8U});                       // "input 'image' must be 8u, got 32f ..."
//   inet::requireChannels(ctx, 0, {1});
//   inet::requireSameSizeAndType(ctx, 0, 1);                  // two-input arithmetic

#include <initializer_list>
#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"

#include "logicnet/VisionTypes.h"

namespace inet {

/// "640x480 CV_8UC3", or "an empty image".
std::string describeMat(const cv::Mat& m);
/// "8u", "16s", "32f", ... for CV_8U, CV_16S, CV_32F, ...
std::string depthName(int depth);
/// The name of input port `i`.
std::string inputName(const ProcessContext& ctx, int i);

/// The image at input `i`; throws when it is missing or empty.
const cv::Mat& requireImage(const ProcessContext& ctx, int i);
/// Throws unless the image at input `i` has one of `depths` (CV_8U, CV_32F, ...).
void requireDepth(const ProcessContext& ctx, int i, std::initializer_list<int> depths);
/// Throws unless the image at input `i` has one of `channels` channels.
void requireChannels(const ProcessContext& ctx, int i, std::initializer_list<int> channels);
/// The same checks with the block's own words for what it expects:
/// "input 'image' must be 8-bit with 1 or 3 channels, got CV_32FC1".
void requireDepth(const ProcessContext& ctx, int i, std::initializer_list<int> depths, const std::string& expected);
void requireChannels(const ProcessContext& ctx, int i, std::initializer_list<int> channels, const std::string& expected);
/// Throws unless the image at input `i` is exactly `type` (CV_8UC1, ...); `hint` says how to get there.
void requireType(const ProcessContext& ctx, int i, int type, const std::string& hint = {});
/// Throws, naming both ports, unless the images at `a` and `b` have the same size.
void requireSameSize(const ProcessContext& ctx, int a, int b);
/// Throws, naming both ports, unless the images at `a` and `b` have the same size and type.
void requireSameSizeAndType(const ProcessContext& ctx, int a, int b);
/// The matrix at input `i` as a single-channel 2-D matrix of any depth: a cv::Mat as it is, or
/// an inet::Table (a feedback loop's history) as CV_64F, its blank cells NaN. Throws, naming
/// the port, when the value is missing, of another type, or a matrix of several channels.
cv::Mat matrixInput(const ProcessContext& ctx, int i);
/// An inet::Table as a CV_64F matrix (rows x widest row), blank cells NaN.
cv::Mat tableToMat(const Table& t);

/// The optional 8-bit single-channel mask at input `i`, which must have the size of `image`;
/// an empty Mat when the input is unlinked or empty.
cv::Mat optionalMask(const ProcessContext& ctx, int i, const cv::Mat& image);

}  // namespace inet
