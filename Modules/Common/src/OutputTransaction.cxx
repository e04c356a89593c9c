#include "dsc/OutputTransaction.h"

#include <cstdio>

#include "dsc/Error.h"
#include "dsc/StagedFile.h"

namespace dsc {

namespace {
thread_local OutputTransaction* openTransaction = nullptr;
}

OutputTransaction::OutputTransaction() {
  if (openTransaction) throw InternalError("an output transaction is already open on this thread");
  openTransaction = this;
}

OutputTransaction::~OutputTransaction() {
  if (openTransaction == this) openTransaction = nullptr;
  if (!done_)
    for (const auto& file : staged_) std::remove(file.first.c_str());
}

OutputTransaction* OutputTransaction::current() { return openTransaction; }

void OutputTransaction::adopt(std::string temporary, std::string destination) {
  staged_.emplace_back(std::move(temporary), std::move(destination));
}

void OutputTransaction::commit() {
  if (openTransaction == this) openTransaction = nullptr;  // files staged from now on are committed at once
  done_ = true;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    try {
      moveIntoPlace(staged_[i].first, staged_[i].second);
    } catch (...) {
      for (std::size_t j = i; j < staged_.size(); ++j) std::remove(staged_[j].first.c_str());
      throw;
    }
  }
  staged_.clear();
}

}  // namespace dsc
