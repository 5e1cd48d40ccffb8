// Loop sizes below which the kernels of this library run serially: an OpenMP region costs
// microseconds (much more on a loaded machine), more than a short loop. Results do not depend
// on it (every reduction is order-independent or done serially).
#pragma once

namespace jetgroove::fdem {

constexpr int kParallelMinCheap = 4096;  // items of a few dozen flops (nodes, boxes, faces)
constexpr int kParallelMinScan = 512;    // participants scanned against 27 cells
constexpr int kParallelMinPairs = 16;    // contact pairs (clipping: microseconds each)

}  // namespace jetgroove::fdem
