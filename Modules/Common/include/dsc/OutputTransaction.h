// The files of one run appear together or not at all. While a transaction is open on a
// thread, every StagedFile committed on that thread is only handed over, finished, under
// its temporary name; commit() then moves them all into place. A transaction that ends
// without commit() (an exception, a cancel) removes them, so the files an earlier run left
// at those paths stay as they were.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dsc {

class OutputTransaction {
 public:
  OutputTransaction();  // throws InternalError if one is already open on this thread
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  // Moves every staged file onto its destination, in the order staged. Throws
  // OutputError if one cannot be moved (the rest are then removed).
  void commit();

  // The transaction open on this thread, or nullptr.
  static OutputTransaction* current();
  // Takes over a finished temporary file (StagedFile::commit calls it).
  void adopt(std::string temporary, std::string destination);

  std::size_t stagedCount() const { return staged_.size(); }

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // {temporary, destination}
  bool done_ = false;
};

}  // namespace dsc
