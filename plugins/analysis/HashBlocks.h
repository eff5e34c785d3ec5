#pragma once
// The perceptual image hashes of OpenCV's img_hash module, and their comparison.

#include <opencv2/img_hash.hpp>

#include "AnalysisCommon.h"

namespace inet::analysis {

/// The common part of the hash blocks: checks the image and outputs the hash of create().
class HashBlock : public AnalysisBlock {
 protected:
  static constexpr In kImage{0, "image"};
  static constexpr Out kHash{0, "hash"};

  void run(ProcessContext& ctx) final;
  virtual cv::Ptr<cv::img_hash::ImgHashBase> create() const = 0;
};

#define INET_HASH_BLOCK(Name)                                          \
  class Name : public HashBlock {                                      \
   public:                                                             \
    static BlockInfo describe();                                       \
                                                                       \
   protected:                                                          \
    cv::Ptr<cv::img_hash::ImgHashBase> create() const override;        \
  }

/// Hash/AverageHash: cv::img_hash::AverageHash.
INET_HASH_BLOCK(AverageHash);
/// Hash/PHash: cv::img_hash::PHash.
INET_HASH_BLOCK(PHash);
/// Hash/BlockMeanHash: cv::img_hash::BlockMeanHash.
INET_HASH_BLOCK(BlockMeanHash);
/// Hash/ColorMomentHash: cv::img_hash::ColorMomentHash.
INET_HASH_BLOCK(ColorMomentHash);
/// Hash/MarrHildrethHash: cv::img_hash::MarrHildrethHash.
INET_HASH_BLOCK(MarrHildrethHash);
/// Hash/RadialVarianceHash: cv::img_hash::RadialVarianceHash.
INET_HASH_BLOCK(RadialVarianceHash);

#undef INET_HASH_BLOCK

/// Hash/CompareHashes: the distance of two hashes by the algorithm's compare().
INET_ANALYSIS_BLOCK(CompareHashes, static constexpr In kHashA{0, "hash-a"}; static constexpr In kHashB{1, "hash-b"};
                    static constexpr Out kDistance{0, "distance"};);

}  // namespace inet::analysis
