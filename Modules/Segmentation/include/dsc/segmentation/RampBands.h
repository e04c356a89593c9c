// The ramps of a first classification: smoothing an edge between a darker and a brighter
// phase (and the scanner's blur before it) turns the step into a ramp, and the thresholds
// give its middle to the phase in between. What results is a band, one or two voxels
// wide, of a phase that is not there: a particle grey along every pore-binder edge of an
// electrode. A voxel of such a band is re-decided on the unsmoothed image: among its own
// class and the classes at the band's two ends, it takes the one whose mean lies nearest
// its value, averaged with its neighbours along the band (across the run's axis, in the
// band too). A real layer of the middle phase keeps its voxels, whose values are its own.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace dsc {

struct RampBandStats {
  long bandVoxels = 0;  // voxels in a band: a run of their class between a darker and a brighter one
  long changed = 0;     // of those, the voxels that took another class
};

// classes: one per voxel, x fastest, 0 the darkest. image: the unsmoothed intensities on
// the same grid. excluded: empty, or one per voxel, non-zero for a voxel outside the
// model (a CT's padding), which is never in a band nor one of its ends and counts for no
// mean. smoothed: null, or the image the classes were thresholded on; each voxel that
// takes another class then takes that class's mean there too, so that the two still
// agree. A band is a run of one class k, at most maxWidth voxels long along an axis, with
// a class below k at one end and one above k at the other. The class means are those of
// `image` over `classes` before the change. The same result for any thread count;
// O(voxels), on all threads, two bytes per voxel besides the inputs.
RampBandStats resolveRampBands(const std::array<int, 3>& size, const std::vector<float>& image,
                               const std::vector<std::uint8_t>& excluded, std::vector<std::uint8_t>& classes,
                               int maxWidth, std::vector<float>* smoothed = nullptr);

}  // namespace dsc
