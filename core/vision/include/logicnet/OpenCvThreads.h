#pragma once
// OpenCV's own parallel loops on the threads of the net that calls them.

namespace inet {

/// Makes OpenCV run its parallel loops (cv::parallel_for_: StereoBM, filters, resize ...) with
/// oneTBB in the arena of the thread that calls them, instead of in an arena of OpenCV's own. A
/// block on an executor thread then shares the executor's threads with the OpenCV call inside
/// it: the executor's idle workers help at once, rather than first leaving the executor's arena
/// for OpenCV's (which costs a net of parallel branches more than the branches gain). Outside any
/// arena, loops run in oneTBB's default arena, as before. cv::setNumThreads(1) still makes
/// OpenCV's loops serial. Call once, at the start of main(), before other threads use OpenCV
/// (cv::parallel::setParallelForBackend is not thread-safe). Returns false when OpenCV refused.
bool shareOpenCvThreads();

}  // namespace inet
