// The machine a bench ran on, for the first line of its table: host name,
// kernel and architecture (uname).
#ifndef MPTP_BENCH_BENCH_MACHINE_H
#define MPTP_BENCH_BENCH_MACHINE_H

#include <sys/utsname.h>

#include <string>

namespace mptp {
namespace bench {

inline std::string machine() {
  struct utsname u {};
  uname(&u);
  return std::string(u.nodename) + " " + u.sysname + " " + u.release + " " + u.machine;
}

}  // namespace bench
}  // namespace mptp

#endif  // MPTP_BENCH_BENCH_MACHINE_H
