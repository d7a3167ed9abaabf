/* Preloaded into the arm64 programs under qemu-user only (docs/ARM64.md): qemu 7.2
 * does not implement setsockopt(IP_MULTICAST_IF) and answers ENOPROTOOPT, which makes
 * Fast DDS drop every UDP output channel of an interface allow-list (no discovery, no
 * data). The option only picks the multicast interface, unused on the loopback
 * profile, so here it succeeds; every other call is the real setsockopt. The shim takes
 * itself out of LD_PRELOAD, so that the programs this one starts (x86 ones too) do not
 * inherit it: an arm64 child gets it again from $PASILLO_TEST_EMULATOR's -E. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>

__attribute__((constructor)) static void forget_preload(void) {
  unsetenv("LD_PRELOAD");
}

int setsockopt(int fd, int level, int name, const void* value, socklen_t length) {
  typedef int (*setsockopt_fn)(int, int, int, const void*, socklen_t);
  static setsockopt_fn real = 0;
  if (real == 0) real = (setsockopt_fn)dlsym(RTLD_NEXT, "setsockopt");
  const int result = real(fd, level, name, value, length);
  if (result != 0 && errno == ENOPROTOOPT && level == IPPROTO_IP && name == IP_MULTICAST_IF) {
    return 0;
  }
  return result;
}
