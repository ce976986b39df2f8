// Host threads standing in for TRaX threads: ids, global registers, barrier,
// semaphores, per-thread random numbers and per-thread output buffers (flushed
// in thread-id order, as trax-sim does at its synchronisation points).
#include "HostMachine.h"

#include "trax/Format.h"
#include "trax/sim/FloatOps.h"
#include "trax/sim/Thread.h"

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#define TRAX_ALWAYS_INLINE inline
#include "trax/host.hpp"

namespace trax::host {

uint32_t *memory = nullptr;
uint32_t memoryWords = 0;

namespace {

struct ThreadState {
  int id = 0;
  uint32_t random = 0;
  unsigned instructions = 0;
  std::string output;
  // Static objects' destructors registered in this thread (trax-cc --host
  // compiles atexit calls as trax_host_atexit): run when its trax_main
  // returns, as on TRaX.
  std::vector<void (*)()> exitFunctions;
};

thread_local ThreadState *self = nullptr;

// The global constructors of the program's translation units, which trax-cc
// --host moves here (compiler/driver/HostGlobals.cpp) so that every TRaX
// thread runs them for its own (thread_local) globals.
std::vector<void (*)()> &threadInitFunctions() {
  static std::vector<void (*)()> functions;
  return functions;
}

struct Machine {
  MachineOptions options;
  std::vector<std::unique_ptr<ThreadState>> threads;
  std::unique_ptr<std::atomic<int>[]> registers;

  std::mutex syncMutex;
  std::condition_variable syncChanged;
  int running = 0;            // threads that have not halted
  int waitingAtBarrier = 0;   // threads inside barrier()
  int waitingOnSemaphore = 0; // threads blocked in semAcquire()
  uint64_t barrierGeneration = 0;
  std::vector<bool> semaphoreTaken;

  // Writes every thread's buffered output in thread-id order (caller holds
  // syncMutex).
  void flushOutput() {
    for (auto &t : threads) {
      if (!t->output.empty()) {
        std::fwrite(t->output.data(), 1, t->output.size(), stdout);
        t->output.clear();
      }
    }
    std::fflush(stdout);
  }
  // Releases the waiting threads when every running thread is at the barrier.
  void releaseBarrierIfComplete() {
    if (waitingAtBarrier > 0 && waitingAtBarrier == running) {
      flushOutput();
      waitingAtBarrier = 0;
      ++barrierGeneration;
      syncChanged.notify_all();
    }
    checkDeadlock();
  }
  // Every running thread blocked, some on a semaphore: nobody is left to
  // release it (as trax-sim, stop with a report instead of hanging).
  void checkDeadlock() {
    if (running > 0 && waitingOnSemaphore > 0 &&
        waitingAtBarrier + waitingOnSemaphore == running) {
      flushOutput();
      std::fprintf(stderr,
                   "trax-host: deadlock: %d thread(s) wait on a semaphore, %d "
                   "at a barrier, "
                   "and no other thread is running\n",
                   waitingOnSemaphore, waitingAtBarrier);
      std::_Exit(1);
    }
  }
};

Machine *machine = nullptr;

ThreadState &current() {
  if (!self) {
    std::fprintf(
        stderr,
        "trax-host: a TRaX operation was called outside a TRaX thread\n");
    std::exit(1);
  }
  return *self;
}

std::atomic<int> &globalRegister(int reg) {
  if (reg < 0 || reg >= machine->options.numGlobals)
    fault("global register number out of range", reg);
  return machine->registers[reg];
}

} // namespace

[[noreturn]] void fault(const char *what, int64_t address) {
  int id = self ? self->id : -1;
  std::fprintf(stderr, "trax-host: thread %d: %s: address %lld (0x%llx)\n", id,
               what, static_cast<long long>(address),
               static_cast<unsigned long long>(address));
  std::fflush(stdout);
  std::_Exit(1);
}

int threadId() { return current().id; }
int coreId() { return current().id / machine->options.tps; }
int l2Id() {
  int tmsPerL2 = (machine->options.tms + machine->options.numL2s - 1) /
                 machine->options.numL2s;
  return coreId() / tmsPerL2;
}

// The same generator and seeding as trax-sim's `rand` (docs/isa.md "Thread
// information").
float rand() {
  return __builtin_bit_cast(float, sim::randomFloatBits(current().random));
}

unsigned clock() { return ++current().instructions; }

int atomicAdd(int reg, int delta) {
  return globalRegister(reg).fetch_add(delta);
}
int incReset(int reg, int limit) {
  std::atomic<int> &r = globalRegister(reg);
  int old = r.load();
  int next;
  do {
    next = static_cast<uint32_t>(old) + 1 == static_cast<uint32_t>(limit)
               ? 0
               : old + 1;
  } while (!r.compare_exchange_weak(old, next));
  return old;
}
int regRead(int reg) { return globalRegister(reg).load(); }
void regSet(int reg, int value) { globalRegister(reg).store(value); }

void barrier() {
  current();
  std::unique_lock lock(machine->syncMutex);
  uint64_t generation = machine->barrierGeneration;
  ++machine->waitingAtBarrier;
  machine->releaseBarrierIfComplete();
  machine->syncChanged.wait(
      lock, [&] { return machine->barrierGeneration != generation; });
}

void semAcquire(int sem) {
  if (sem < 0 || sem >= machine->options.numGlobals)
    fault("semaphore number out of range", sem);
  std::unique_lock lock(machine->syncMutex);
  if (machine->semaphoreTaken[sem]) {
    ++machine->waitingOnSemaphore;
    machine->checkDeadlock();
    machine->syncChanged.wait(lock,
                              [&] { return !machine->semaphoreTaken[sem]; });
    --machine->waitingOnSemaphore;
  }
  machine->semaphoreTaken[sem] = true;
}

void semRelease(int sem) {
  if (sem < 0 || sem >= machine->options.numGlobals)
    fault("semaphore number out of range", sem);
  std::lock_guard lock(machine->syncMutex);
  if (!machine->semaphoreTaken[sem])
    fault("release of a semaphore that is not held", sem);
  machine->semaphoreTaken[sem] = false;
  machine->syncChanged.notify_all();
}

void printInt(int value) { current().output += formatPrintInt(value); }
void printFloat(float value) { current().output += formatPrintFloat(value); }

void print(const char *format, const uint32_t *words, int count,
           const char *const *strings) {
  ThreadState &t = current();
  try {
    t.output += formatPrint(
        format,
        [&](uint32_t index) -> uint32_t {
          if (index >= static_cast<uint32_t>(count))
            throw FormatError("printf: the format string has more conversions "
                              "than arguments");
          return words[index];
        },
        [&](uint32_t index) -> std::string {
          if (index >= static_cast<uint32_t>(count) || !strings[index])
            throw FormatError("printf: %s argument is not a string");
          return strings[index];
        });
  } catch (const std::exception &e) {
    std::fprintf(stderr, "trax-host: thread %d: %s (format \"%s\")\n", t.id,
                 e.what(), format);
    std::_Exit(1);
  }
}

// Correctly rounded, bit for bit what TRaX's frsqrt gives.
float rsqrt(float x) {
  return __builtin_bit_cast(
      float, sim::frsqrtCorrect(__builtin_bit_cast(uint32_t, x)));
}

void runThreads(const MachineOptions &options, void (*entry)()) {
  Machine m;
  m.options = options;
  int count = options.tms * options.tps;
  m.registers = std::make_unique<std::atomic<int>[]>(options.numGlobals);
  m.semaphoreTaken.assign(options.numGlobals, false);
  m.running = count;
  for (int i = 0; i < count; ++i) {
    auto t = std::make_unique<ThreadState>();
    t->id = i;
    t->random = sim::seedRandom(options.seed, static_cast<uint32_t>(i));
    m.threads.push_back(std::move(t));
  }
  machine = &m;
  std::vector<std::thread> workers;
  workers.reserve(count);
  for (int i = 0; i < count; ++i) {
    workers.emplace_back([&m, i, entry] {
      self = m.threads[i].get();
      for (void (*init)() : threadInitFunctions())
        init(); // this thread's copy of the globals, as on TRaX
      entry();
      while (!self->exitFunctions.empty()) {
        void (*f)() = self->exitFunctions.back();
        self->exitFunctions.pop_back();
        f();
      }
      std::lock_guard lock(m.syncMutex);
      --m.running; // a halted thread no longer counts for barriers
      m.releaseBarrierIfComplete();
    });
  }
  for (auto &w : workers)
    w.join();
  m.flushOutput();
  machine = nullptr;
}

} // namespace trax::host

extern "C" void trax_host_register_thread_init(void (*function)()) {
  trax::host::threadInitFunctions().push_back(function);
}

// atexit of --host programs: inside a TRaX thread, the thread's own list;
// outside one (a namespace-scope object's constructor before trax_main), the
// process's.
extern "C" int trax_host_atexit(void (*function)()) {
  if (!trax::host::self)
    return std::atexit(function);
  trax::host::self->exitFunctions.push_back(function);
  return 0;
}
