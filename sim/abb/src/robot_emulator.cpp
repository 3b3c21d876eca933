#include "hfvc/sim/abb/robot_emulator.hpp"

namespace hfvc::sim::abb {

RobotEmulator::RobotEmulator(const EgmEmulatorSettings& egm, const RwsServerSettings& rws,
                             std::shared_ptr<Plant> plant)
    : egm_(std::make_unique<EgmEmulator>(egm, std::move(plant))) {
  EgmEmulator* e = egm_.get();
  RwsHooks hooks;
  hooks.on_signal = [this, e](const std::string& name, const std::string& old_value,
                              const std::string& new_value) {
    const bool rising = old_value == "0" && new_value == "1";
    if (!rising) return;
    if (name == "EGM_START_POSE" && rws_->rapid_running() && rws_->motors_on()) {
      e->start_session();
    } else if (name == "EGM_STOP") {
      e->stop_session(SessionEnd::kStopped);
    }
  };
  hooks.on_rapid = [e](bool running) {
    if (!running) e->stop_session(SessionEnd::kStopped);
  };
  hooks.on_motors = [e](bool on) {
    if (!on) e->inject(EgmFault::kMotorsOff);
  };
  rws_ = std::make_unique<RwsServer>(rws, std::move(hooks));
  egm_->start();
}

RobotEmulator::~RobotEmulator() {
  rws_.reset();  // no hook may run into a stopped emulator
  egm_->stop();
}

}  // namespace hfvc::sim::abb
