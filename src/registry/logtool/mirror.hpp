// The network a trace describes, rebuilt from its event records into a real
// asn::net::Network (never stepped): registrations, amputations, sensor
// values, goals, followers, weights, parameters, disabled flags. Observers attached
// to it (the text log) hear each event exactly as during the run.
#pragma once

#include <set>
#include <string>

#include "asn/network/network.hpp"
#include "run_reader.hpp"

namespace asn::logtool {

// The skills executing (selected, not yet completed), kept up to date from the
// event records: a completion or an amputation ends one; a log opened or
// switched on again tells them anew, with "executing": true on their register record.
void track_executing(const Record& rec, std::set<std::string>& executing);

class Mirror {
 public:
  // Applies `rec` if it is an event that changes the network; returns an
  // error text when the record is malformed or the network refuses it
  // (empty otherwise, also for records it has no use for).
  std::string apply(const Record& rec);

  asn::net::Network& net() { return net_; }
  const asn::net::Network& net() const { return net_; }
  // Skills once registered, still known after their amputation.
  bool ever_registered(std::string_view skill) const;

 private:
  asn::net::Network net_;
  std::vector<std::string> all_skills_;
};

}  // namespace asn::logtool
