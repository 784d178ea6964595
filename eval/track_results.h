// Feature tracks made elsewhere, read for scoring (grove score --kind tracks): a CSV with a header
// naming track, frame, u and v (or x and y), a row a tracked position. Pixels are OpenCV's, as the
// Recording's: the top-left pixel's centre at (0, 0), u right, v down; frames are the run's camera
// frame numbers (camera/frames/NNNNNN.png, from 0). A track is any label; its rows may come in any
// order but cover consecutive frames, once each (a tracker that re-finds a feature after a gap
// starts a new track).
#pragma once

#include <string>
#include <vector>

#include "eval/tracking_score.h"

namespace grove::eval {

// InputError naming the file, the line and the column of the first row that is not a tracked
// position: a frame outside 0 … frames − 1, a coordinate that is not a finite number, a frame a
// track already has (naming both lines) or a gap in a track's frames.
std::vector<TrackToScore> ParseTracks(const std::string& text, const std::string& file, int frames);

}  // namespace grove::eval
