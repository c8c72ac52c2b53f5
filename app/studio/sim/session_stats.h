#pragma once
// The running AEL and AER of a studio session (paper §II-C): means of episode length and
// return over the episodes finished since the studio started.
namespace avt {

class SessionStats {
 public:
  void add_episode(int length_steps, double episode_return);
  int episodes() const { return episodes_; }
  double ael() const { return episodes_ ? total_length_ / episodes_ : 0; }  // steps
  double aer() const { return episodes_ ? total_return_ / episodes_ : 0; }  // reward units

 private:
  int episodes_ = 0;
  double total_length_ = 0;  // steps
  double total_return_ = 0;
};

}  // namespace avt
