// A check of a Gmsh .msh file before Gmsh reads it. Gmsh 4.8 reads element lines without
// checking them: a line whose node count does not match its element type, or that names a
// node the file does not declare, crashed it inside MElementFactory (found by the fuzz
// target). The check covers the ASCII formats 2.2 and 4.1 and the element types otmsoil reads.
#pragma once

#include <istream>
#include <string>

namespace otm {

// Throws SceneError "<where> line <n>: <problem>" if the file is binary or of another version,
// if a $Nodes or $Elements section is cut short or has a line of the wrong length, if an
// element is not a point (Gmsh type 15), a line (1) or a triangle (2), or if it names a node
// that $Nodes does not declare.
void check_msh(std::istream& in, const std::string& where);

}  // namespace otm
