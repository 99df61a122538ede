// See csv_second_half.hpp.
#include "io/csv_second_half.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/huge_pages.hpp"

namespace imucal::host::csv_detail {
namespace {

// pread until `n` bytes or the end; the bytes read, or -1 on an error.
long long read_at(int fd, char* dst, std::size_t n, std::uint64_t at) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = pread(fd, dst + got, n - got, static_cast<off_t>(at + got));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return -1;
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  return static_cast<long long>(got);
}

// Gives the pages wholly inside [p, p + bytes) back to the kernel (their contents are not needed).
void release_pages(void* p, std::size_t bytes) {
  const long page = sysconf(_SC_PAGESIZE);
  const auto pg = static_cast<std::uintptr_t>(page > 0 ? page : 4096);
  const auto b = (reinterpret_cast<std::uintptr_t>(p) + pg - 1) & ~(pg - 1);
  const auto e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(pg - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_DONTNEED);
}

}  // namespace

std::uint64_t line_start_after(int fd, std::uint64_t from, std::uint64_t file_bytes) {
  constexpr std::size_t kLook = std::size_t{1} << 20;
  if (from >= file_bytes) return 0;
  std::vector<char> buf(kLook);
  const long long n = read_at(fd, buf.data(), kLook, from);
  if (n <= 0) return 0;
  const void* nl = std::memchr(buf.data(), '\n', static_cast<std::size_t>(n));
  if (nl == nullptr) return 0;
  const auto at = from + static_cast<std::uint64_t>(static_cast<const char*>(nl) - buf.data()) + 1;
  return at < file_bytes ? at : 0;
}

void parse_second_half(int fd, std::uint64_t begin, std::uint64_t file_bytes, const Columns& layout,
                       const std::string& path, const CsvReadOptions& opt, std::size_t rows_hint,
                       const std::atomic<bool>& cancel, SecondHalf& out) {
  out = SecondHalf{};
  out.cols.resize(layout.header.size());
  Columns mine;
  mine.header = layout.header;
  mine.n_fields = layout.n_fields;
  mine.t_index = layout.t_index;
  for (auto& col : out.cols) {
    col.reserve(rows_hint);
    huge_pages(col.data(), rows_hint * sizeof(double));
    mine.num.push_back(&col);
    mine.txt.push_back(nullptr);
  }
  RowParser parser(path, opt, mine);
  RowLines lines;  // the rows' lines are numbered by the caller, who knows where the file's first half ends
  std::size_t lineno = 0;
  std::vector<char> buf(kBlockBytes + kPadBytes, '\0');
  std::uint64_t at = begin;  // file offset of buf[0]
  std::size_t have = 0;
  while (!cancel.load(std::memory_order_relaxed)) {
    const std::size_t want = static_cast<std::size_t>(
        std::min<std::uint64_t>(kBlockBytes - have, file_bytes - std::min(file_bytes, at + have)));
    const long long n = read_at(fd, buf.data() + have, want, at + have);
    if (n < 0) break;  // the calling thread reads from `at` and reports the error
    have += static_cast<std::size_t>(n);
    std::memset(buf.data() + have, 0, kPadBytes);
    const void* nl = memrchr(buf.data(), '\n', have);
    // No whole line buffered: the end of the file without a '\n', or a line longer than a block.
    if (nl == nullptr) break;
    const char* lines_end = static_cast<const char*>(nl) + 1;
    const char* p = parser.plain_rows(buf.data(), lines_end, lineno, lines);
    const auto took = static_cast<std::size_t>(p - buf.data());
    at += took;
    if (p < lines_end) break;  // a line the fast path does not take
    std::memmove(buf.data(), buf.data() + took, have - took);
    have -= took;
  }
  out.stop = at;
  out.rows = lines.size();
  if (layout.t_index != SIZE_MAX && out.rows > 0) {
    out.first_t = out.cols[layout.t_index].front();
    out.last_t = parser.last_t();
  }
}

void append_second_half(SecondHalf& out, const Columns& c) {
  constexpr std::size_t kPiece = (std::size_t{2} << 20) / sizeof(double);  // 2 MiB a copy
  for (std::size_t i = 0; i < out.cols.size(); ++i) {
    std::vector<double>& src = out.cols[i];
    std::vector<double>& dst = *c.num[i];
    dst.reserve(dst.size() + src.size());
    for (std::size_t k = 0; k < src.size(); k += kPiece) {
      const std::size_t e = std::min(src.size(), k + kPiece);
      dst.insert(dst.end(), src.begin() + static_cast<std::ptrdiff_t>(k),
                 src.begin() + static_cast<std::ptrdiff_t>(e));
      release_pages(src.data() + k, (e - k) * sizeof(double));
    }
    std::vector<double>().swap(src);
  }
}

}  // namespace imucal::host::csv_detail
