// The cases of a batch: every DICOM series below a folder (or below each folder of a
// list file), and every volume file a list names (or the one volume given); each with its output folder and a
// decision (segment it, or skip it and why).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dsc/image/Volume.h"
#include "dsc/io/DicomInventory.h"
#include "dsc/segmentation/RunEstimate.h"

namespace dsc::batch {

struct BatchCase {
  bool dicom = false;
  DicomSeriesRecord series;  // dicom: the series (files, identity, decision)
  std::string volume;        // else: the volume file
  std::optional<ImageGeometry> header;  // a volume file's, once estimateCases read it
  std::string outputDir;     // OUTPUT_DIR/<PatientID>/<StudyInstanceUID>/<SeriesInstanceUID>, or
                             // OUTPUT_DIR/volumes/<file stem>
  bool segment = true;
  std::string reason;        // why not, one sentence
  std::uint64_t estimateMB = 0;       // peak memory of its run, an upper bound (RunEstimate.h)
  std::uint64_t estimateMinutes = 1;  // its run time on 2 cores, rounded up

  std::string key() const { return dicom ? series.seriesUid : volume; }
  // "256x256x35" (and "0.5x0.5x2.5" mm) for a series or a volume file whose header was
  // read, "" otherwise.
  std::string sizeText() const;
  std::string spacingText() const;
};

// A path component every file system takes: letters, digits, '.', '-', '_' kept, any
// other byte '_', at most 64 characters, never "", "." or "..".
std::string safeName(const std::string& text, const std::string& fallback);

// INPUT is a folder (searched for DICOM series), one volume file (by its extension:
// .nrrd .nhdr .nii .nii.gz .mha .mhd .tif .tiff) or a text file of paths, one per line
// (a CSV's first column; '#' starts a comment; relative to the list's folder), each a
// folder or a volume file. Throws InputError for a missing input, an unreadable list
// entry, or an output folder inside an input folder (outputs must not be written
// into the input tree).
std::vector<BatchCase> collectCases(const std::string& input, const std::string& outputDir,
                                    const DicomInventoryParameters& p);

// How every case will be run, for its estimate: the segmentation options' parameters,
// --edge-length in mm (0: not given), which a case's spacing turns into voxel lengths
// (edgeInVoxelLengths), and --spacing (which replaces the spacing a series or a file
// states).
struct CaseEstimateOptions {
  RunEstimateParameters run;
  double edgeLengthMm = 0.0;
  std::optional<std::array<double, 3>> spacing;
};

// Sets each case's estimate (RunEstimate.h): a series by its rows, columns, slices and
// spacing; a volume file by its header, read in the reader's child process with the
// header's checks (ReadOptions::headerOnly). A file whose header fails them is
// estimated by its size on disk; its case then fails when it runs.
void estimateCases(std::vector<BatchCase>& cases, const CaseEstimateOptions& options);

}  // namespace dsc::batch
