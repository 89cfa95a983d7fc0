#include "fourlegs/formation/formation.hpp"

namespace fourlegs::formation {

role::Role second_role(Formation formation) {
  return formation == Formation::StrikerDefender ? role::Role::Striker : role::Role::Supporter;
}

}  // namespace fourlegs::formation
