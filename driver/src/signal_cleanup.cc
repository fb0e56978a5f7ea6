#include "driver/signal_cleanup.h"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include <pthread.h>
#include <unistd.h>

namespace driver::signal_cleanup {
namespace {

constexpr int kSlots = 4096;  // a run writes a few hundred files at most
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

struct Slot {
  std::atomic<char*> path{nullptr};
  std::atomic<bool> directory{false};
};
Slot g_slots[kSlots];
std::atomic<int> g_used{0};  // slots [0, g_used) may hold a path

void on_signal(int sig) {
  const int used = g_used.load();
  for (int i = 0; i < used; ++i) {
    char* p = g_slots[i].path.load();
    if (p && !g_slots[i].directory.load()) ::unlink(p);
  }
  // Innermost directories were created last.
  for (int i = used - 1; i >= 0; --i) {
    char* p = g_slots[i].path.load();
    if (p && g_slots[i].directory.load()) ::rmdir(p);
  }
  // SA_RESETHAND restored the default action; SA_NODEFER lets it act now.
  ::raise(sig);
}

// Only where the default action would end the process: an ignored signal
// stays ignored, and a handler of the program's own is left alone.
void install() {
  for (int sig : kSignals) {
    struct sigaction old;
    if (::sigaction(sig, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND | SA_NODEFER;
    ::sigaction(sig, &sa, nullptr);
  }
}

sigset_t signal_set() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : kSignals) sigaddset(&set, sig);
  return set;
}

}  // namespace

int add(const std::string& path, bool directory) {
  install();  // again each time: after a handler was reset to the default, ours comes back
  char* copy = ::strdup(path.c_str());
  if (!copy) return -1;
  for (int i = 0; i < kSlots; ++i) {
    char* expected = nullptr;
    // Set the kind first: the handler reads it only once the path is there.
    if (g_slots[i].path.load() != nullptr) continue;
    g_slots[i].directory.store(directory);
    if (g_slots[i].path.compare_exchange_strong(expected, copy)) {
      int used = g_used.load();
      while (used < i + 1 && !g_used.compare_exchange_weak(used, i + 1)) {
      }
      return i;
    }
  }
  std::free(copy);
  return -1;
}

void release(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  char* p = g_slots[slot].path.exchange(nullptr);
  std::free(p);
}

Block::Block() {
  const sigset_t set = signal_set();
  ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

Block::~Block() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

}  // namespace driver::signal_cleanup
