/* A CLOCK_REALTIME step for the processes under test only (LD_PRELOAD): every wall-clock read
 * (clock_gettime(CLOCK_REALTIME*), gettimeofday, time) gets the offset, in ns, held in the 8-byte
 * file named by S2D_CLOCK_STEP_FILE, which the test rewrites mid-trial. Monotonic clocks are left
 * alone. Why not `date -s`: the machine is shared, and stepping its clock would step every other build
 * and test on it (ninja's mtimes, their timers); a time namespace offsets only the monotonic and boot
 * clocks; and the wall clock is read in several places (the store's wall_clock, the DDS stamps,
 * Cyclone itself), so no one function of ours can stand in for it. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

static volatile const int64_t* step_ns; /* mapped once; NULL: no step */
static int (*real_clock_gettime)(clockid_t, struct timespec*);

static void init(void) {
  if (real_clock_gettime) return;
  real_clock_gettime = (int (*)(clockid_t, struct timespec*))dlsym(RTLD_NEXT, "clock_gettime");
  const char* path = getenv("S2D_CLOCK_STEP_FILE");
  if (!path) return;
  int fd = open(path, O_RDONLY);
  if (fd < 0) return;
  void* p = mmap(NULL, sizeof(int64_t), PROT_READ, MAP_SHARED, fd, 0);
  close(fd);
  if (p != MAP_FAILED) step_ns = (volatile const int64_t*)p;
}

static void shift(struct timespec* ts) {
  if (!step_ns) return;
  int64_t ns = (int64_t)ts->tv_sec * 1000000000LL + ts->tv_nsec + *step_ns;
  ts->tv_sec = (time_t)(ns / 1000000000LL);
  ts->tv_nsec = (long)(ns % 1000000000LL);
}

static int is_wall(clockid_t c) {
  return c == CLOCK_REALTIME || c == CLOCK_REALTIME_COARSE;
}

int clock_gettime(clockid_t c, struct timespec* ts) {
  init();
  int r = real_clock_gettime(c, ts);
  if (r == 0 && is_wall(c)) shift(ts);
  return r;
}

int gettimeofday(struct timeval* restrict tv, void* restrict tz) {
  (void)tz; /* obsolete; glibc ignores it too */
  struct timespec ts;
  int r = clock_gettime(CLOCK_REALTIME, &ts);
  if (r == 0) {
    tv->tv_sec = ts.tv_sec;
    tv->tv_usec = ts.tv_nsec / 1000;
  }
  return r;
}

time_t time(time_t* out) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  if (out) *out = ts.tv_sec;
  return ts.tv_sec;
}
