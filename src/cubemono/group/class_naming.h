#pragma once
/// \file class_naming.h
/// Naming the conjugacy classes of a group by a rule on its elements, checked: the rule must be a
/// class function (one name per class), separate the classes (no name twice), and predict every
/// class size from the name's leading number (E and Ebar have size 1). The classes are then
/// ordered as the list of names says. Used for the cube groups (cube_groups.h) and the other
/// polyhedral groups (polyhedral_groups.h) alike.
#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

#include "cubemono/group/finite_group.h"

namespace cubemono {

/// G has name, table, classes, class_names and class_of (CubeGroup, PolyhedralGroup).
/// \throws std::logic_error naming the group and the rule that failed.
template <class G>
void name_classes(G& g, const std::vector<std::string>& order, const std::vector<std::string>& element_names) {
  std::vector<std::vector<int>> classes = conjugacy_classes(g.table);
  if (classes.size() != order.size())
    throw std::logic_error(g.name + ": found " + std::to_string(classes.size()) + " classes, expected " + std::to_string(order.size()));
  g.classes.assign(order.size(), {});
  for (const auto& cls : classes) {
    const std::string& name = element_names[static_cast<std::size_t>(cls.front())];
    for (int e : cls)
      if (element_names[static_cast<std::size_t>(e)] != name) throw std::logic_error(g.name + ": class naming rule is not a class function");
    auto it = std::find(order.begin(), order.end(), name);
    if (it == order.end()) throw std::logic_error(g.name + ": unexpected class name " + name);
    const std::size_t slot = static_cast<std::size_t>(it - order.begin());
    if (!g.classes[slot].empty()) throw std::logic_error(g.name + ": two classes named " + name);
    // The leading number of a name is the class size (E and Ebar have size 1).
    const std::size_t size = std::isdigit(static_cast<unsigned char>(name[0])) ? std::stoul(name) : 1;
    if (cls.size() != size) throw std::logic_error(g.name + ": class " + name + " has the wrong size");
    g.classes[slot] = cls;
  }
  g.class_names = order;
  g.class_of = class_of_elements(g.classes, g.table.order());
}

}  // namespace cubemono
