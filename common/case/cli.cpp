#include "common/case/cli.h"

#include <iostream>
#include <stdexcept>

#include "common/case/case_spec.h"
#include "common/mesh/mesh.h"

namespace psm::cases {

int run_command_line(const std::string& program, const std::string& usage,
                     const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {  // the command line itself
    std::cerr << program << ": " << e.what() << "\n" << usage;
    return 2;
  } catch (const CaseError& e) {  // names file, key, value and the valid range
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const mesh::MeshError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // a run that failed (guard, no convergence, I/O)
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace psm::cases
