#pragma once
// ISO 20685-1's allowable differences between a scan-derived measurement and its reference,
// with the body measurement keys assigned to its classes as MEASUREMENTS.md §6 does (mm):
// 9 for large girths, 5 for segment lengths and depths, 4 for heights, small girths and
// breadths.
#include <map>
#include <string>

namespace sartor::testing {

inline double allowableDifference(const std::string& key) {
  static const std::map<std::string, double> e{
      {"bust_girth", 9}, {"chest_girth", 9}, {"underbust_girth", 9}, {"waist_girth", 9}, {"hip_girth", 9},
      {"shoulder_width", 5}, {"back_neck_to_waist", 5}, {"arm_length", 5}, {"shoulder_length", 5}, {"across_back_width", 5},
      {"across_front_width", 5}, {"front_neck_to_waist", 5}, {"outside_leg_length", 5}, {"total_crotch_length", 5}};
  const auto it = e.find(key);
  return it == e.end() ? 4.0 : it->second;
}

}  // namespace sartor::testing
