// The CSV training log: see epoch_csv_log.hpp.
#include "train/epoch_csv_log.hpp"

#include <cmath>

#include "io/errors.hpp"

namespace imucal::host::train {

std::string log_number(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

EpochCsvLog::EpochCsvLog(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (file_ == nullptr) throw InputError(path + ": cannot write the training log");
  std::fputs("epoch,learn_rate,train_loss,train_rmse,validation_loss,validation_rmse\n", file_);
  std::fflush(file_);
}

void EpochCsvLog::on_epoch(const EpochLog& e) {
  std::fprintf(file_, "%d,%s,%s,%s,%s,%s\n", e.epoch, log_number(e.learn_rate).c_str(),
               log_number(e.train_loss).c_str(), log_number(e.train_rmse).c_str(),
               log_number(e.validation_loss).c_str(), log_number(e.validation_rmse).c_str());
  std::fflush(file_);
}

void EpochCsvLog::close() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace imucal::host::train
