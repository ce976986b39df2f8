#include "trax/timing/Dram.h"

#include <algorithm>
#include <cmath>

namespace trax::timing {

namespace {
uint32_t cycles(double ns, double ghz) {
  return static_cast<uint32_t>(std::ceil(ns * ghz - 1e-9));
}
} // namespace

DramModel::DramModel(const DramConfig &config, uint32_t lineBytes,
                     double clockGHz)
    : config_(config), lineBytes_(lineBytes),
      linesPerRow_(std::max(1u, config.rowBytes / lineBytes)),
      cas_(cycles(config.tCasNs, clockGHz)),
      rcd_(cycles(config.tRcdNs, clockGHz)),
      rp_(cycles(config.tRpNs, clockGHz)),
      burst_(std::max(1u, cycles(lineBytes / config.channelGBps, clockGHz))),
      controller_(cycles(config.controllerNs, clockGHz)),
      banks_(size_t(config.channels) * config.banksPerChannel),
      busFreeAt_(config.channels, 0), stats_(config.channels) {}

uint64_t DramModel::access(uint32_t lineAddress, uint64_t arrival,
                           bool isWrite) {
  // Consecutive lines go to consecutive channels, then fill a row of one bank,
  // then move on to the next bank: streams keep rows open and spread over every
  // channel.
  const uint32_t channel = lineAddress % config_.channels;
  const uint32_t inChannel = lineAddress / config_.channels;
  const uint32_t bankIndex =
      (inChannel / linesPerRow_) % config_.banksPerChannel;
  const int64_t row = inChannel / linesPerRow_ / config_.banksPerChannel;
  DramChannelStats &s = stats_[channel];
  if (config_.flat) {
    (isWrite ? s.writes : s.reads)++;
    if (!isWrite)
      s.readLatencySum += config_.flatLatency;
    return arrival + config_.flatLatency;
  }
  Bank &bank = banks_[size_t(channel) * config_.banksPerChannel + bankIndex];
  const uint64_t start = std::max(arrival + controller_, bank.readyAt);
  // The column command (read or write) follows the precharge and activate the
  // row needs; its data move tCAS later, after the channel bus's previous
  // burst.
  uint64_t column;
  if (bank.openRow == row) {
    ++s.rowHits;
    column = start;
  } else if (bank.openRow < 0) {
    ++s.rowEmpty;
    column = start + rcd_;
  } else {
    ++s.rowConflicts;
    column = start + rp_ + rcd_;
  }
  bank.openRow = row;
  const uint64_t busStart = std::max(column + cas_, busFreeAt_[channel]);
  busFreeAt_[channel] = busStart + burst_;
  // Column commands to an open row pipeline: the next may follow one burst
  // (tCCD = BL/2 clocks for DDR3's BL8) after this one, so a stream of row hits
  // moves data at the bus's peak rate.
  bank.readyAt = column + burst_;
  s.busyCycles += burst_;
  const uint64_t done = busStart + burst_;
  if (isWrite) {
    ++s.writes;
  } else {
    ++s.reads;
    s.readLatencySum += done - arrival;
  }
  return done;
}

} // namespace trax::timing
