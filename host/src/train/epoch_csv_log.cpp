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

EpochCsvLog::EpochCsvLog(const std::string& path, const std::vector<std::string>& outputs)
    : file_(std::fopen(path.c_str(), "w")), outputs_(outputs.size()) {
  if (file_ == nullptr) throw InputError(path + ": cannot write the training log");
  std::string header = "epoch,learn_rate,train_loss,train_rmse,validation_loss,validation_rmse";
  for (const char* part : {"train", "validation"})
    for (const std::string& o : outputs) header += std::string(",") + part + "_rmse_" + o;
  std::fputs((header + "\n").c_str(), file_);
  std::fflush(file_);
}

void EpochCsvLog::on_epoch(const EpochLog& e) {
  std::string row = std::to_string(e.epoch) + "," + log_number(e.learn_rate) + "," +
                    log_number(e.train_loss) + "," + log_number(e.train_rmse) + "," +
                    log_number(e.validation_loss) + "," + log_number(e.validation_rmse);
  for (const std::vector<double>* v : {&e.train_rmse_outputs, &e.validation_rmse_outputs})
    for (std::size_t k = 0; k < outputs_; ++k)
      row += "," + (k < v->size() ? log_number((*v)[k]) : std::string());
  std::fputs((row + "\n").c_str(), file_);
  std::fflush(file_);
}

void EpochCsvLog::close() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace imucal::host::train
