// Loads a scenario, runs its world and prints the chosen method and its total, as `tillsim run`
// does in its summary: the line the CI compares with the program's.
#include <cstdio>
#include <exception>

#include <tillsim/tillsim.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO\n");
    return 2;
  }
  try {
    const tillsim::Scenario s = tillsim::load_scenario(argv[1]);
    tillsim::World world(s);
    world.run();
    std::printf("method %s: total %.2f s\n", world.result().method.c_str(), world.result().total_s);
  } catch (const tillsim::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
