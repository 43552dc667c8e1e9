#pragma once
// Samples no surface of the part supports: outliers (a scanner's stray returns, a speck of
// dust) and small clusters far from the part (a bit of the turntable, a clamp's tip).
// Real scans carry both; sliced as they are, an outlier bends the MLS surface within its
// reach and a cluster becomes a part of its own. Found from the samples' neighbours alone,
// before any analysis (docs/input.md, "Outliers and stray clusters").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mls_surface.hpp"
#include "core/point_cloud.hpp"

namespace mlslice {

// An outlier has fewer than kMinSupport other samples within the kernel's cutoff (3 h).
// Measured on 14 clouds of the corpus (20k and 100k points, clean and at 0.2 % noise, the
// heat sink's 0.3 mm blade edge, the plate of 16 parts, the cone tips, the text): every
// sample has at least 30 (the heat sink at 20k), most over 40; kMinSupport is a factor 5
// below.
constexpr std::size_t kMinSupport = 6;
// A part of the samples (neighbours within kSamplePartsRadius h, as the analysis's check of
// the component count) with fewer than this fraction of the largest part's samples is a
// small cluster. On the corpus's plate of 16 parts the smallest (the washer) holds 24 % of
// the largest's samples, on Debian's example018 (9 parts) 50 %; a clamp's tip or a bit of
// the turntable in a scan of a part holds well under 1 %.
constexpr double kSmallPartFraction = 0.01;

struct SampleCluster {
  std::size_t samples = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mean position (mm)
  BoundingBox box;
};

// More than this fraction of a scan found stray means h does not fit the samples (a
// --mls-h far under their spacing leaves most samples with too few neighbours within 3 h,
// and splits the scan into clusters), not a scan's outliers, which are a fraction of a
// percent (none of the corpus's 38 clouds has one): an error rather than dropping them.
constexpr double kMaxStrayFraction = 0.05;

// Indices refer to the cloud of the surface searched, before anything is dropped (and
// before any later reordering of the cloud).
struct StraySamples {
  std::vector<std::uint32_t> outliers;         // in cloud order
  std::vector<SampleCluster> small_clusters;   // largest first
  std::vector<std::uint32_t> cluster_samples;  // the clusters' samples, in cloud order
  std::size_t parts = 0;                       // parts of the samples without the outliers
};

// `part_radius`: the neighbour distance (mm) that joins samples into one part, at most the
// surface's cutoff.
StraySamples find_stray_samples(const MlsSurface& surface, double part_radius);

// The cloud without the samples listed (sorted, in cloud order).
PointCloud without_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& drop);

}  // namespace mlslice
