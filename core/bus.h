#pragma once
// The bus of docs/design.md, "What runs": the world, the robots and the monitor talk only
// through it. InMemoryBus (below) dispatches synchronously inside one
// process; the DDS bus (dds/dds_bus.h) carries the same messages between
// processes.
// The robot-to-robot radio is separate (core/radio.h): it is lossy on
// purpose, the bus is not.

#include <vector>

#include "core/messages.h"

namespace swarm {

class FrameHandler {
 public:
  virtual ~FrameHandler() = default;
  virtual void on_frame(const Frame& f) = 0;
};
class MotorHandler {
 public:
  virtual ~MotorHandler() = default;
  virtual void on_motor(const MotorCommand& m) = 0;
};
class ReportHandler {
 public:
  virtual ~ReportHandler() = default;
  virtual void on_report(const EvaluationReport& r) = 0;
};
class StatusHandler {
 public:
  virtual ~StatusHandler() = default;
  virtual void on_status(const WorldStatus& s) = 0;
};

class Bus {
 public:
  virtual ~Bus() = default;
  virtual void publish(const Frame& f) = 0;             // world -> robots
  virtual void publish(const MotorCommand& m) = 0;      // robot -> world
  virtual void publish(const EvaluationReport& r) = 0;  // robot -> monitor
  virtual void publish(const WorldStatus& s) = 0;       // world -> monitor
};

// Synchronous, in publish order: a frame published reaches every robot
// before publish() returns, and the motors they publish in answer reach the
// world before that. Deterministic by construction.
class InMemoryBus : public Bus {
 public:
  void add(FrameHandler* h) { frames_.push_back(h); }
  void add(MotorHandler* h) { motors_.push_back(h); }
  void add(ReportHandler* h) { reports_.push_back(h); }
  void add(StatusHandler* h) { statuses_.push_back(h); }

  void publish(const Frame& f) override {
    for (auto* h : frames_) h->on_frame(f);
  }
  void publish(const MotorCommand& m) override {
    for (auto* h : motors_) h->on_motor(m);
  }
  void publish(const EvaluationReport& r) override {
    for (auto* h : reports_) h->on_report(r);
  }
  void publish(const WorldStatus& s) override {
    for (auto* h : statuses_) h->on_status(s);
  }

 private:
  std::vector<FrameHandler*> frames_;
  std::vector<MotorHandler*> motors_;
  std::vector<ReportHandler*> reports_;
  std::vector<StatusHandler*> statuses_;
};

}  // namespace swarm
