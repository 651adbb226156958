#pragma once
// Contacts CSV: the companion of a disc-state file (contacts_final.csv beside state_final.csv), one
// row per disc-disc contact, disc-wall contact and bond, with the tangential springs, so that a run
// continued from the state ([discs_file] contacts_path) keeps its contact history; and the solver's
// bookkeeping rows that make such a continuation bit-identical. The columns and kinds are documented
// in docs/scene_reference.md ("The contacts file"):
//   kind,id_i,id_j,wall,feature,slot,x,y,nx,ny,overlap,fn,ft,sliding,xi,rest_length,vx,vy,omega,fx,fy,torque
// Cells a kind does not use are empty. Numbers have 17 significant digits (they read back exactly).
#include <map>
#include <string>
#include <vector>

namespace dem2d {

struct ContactRow {
  std::string kind;      // disc | contact | near | wall | bond
  int id_i = -1, id_j = -1;
  std::string wall;      // wall rows: the wall's name
  int feature = -1, slot = -1;  // wall rows: the wall feature (face/tip number) and history slot
  double x = 0, y = 0, nx = 0, ny = 0, overlap = 0, fn = 0, ft = 0;
  int sliding = 0;
  double xi = 0, rest_length = 0;
  double vx = 0, vy = 0, omega = 0, fx = 0, fy = 0, torque = 0;  // disc rows
  long line = 0;         // where it was read (0 when made in memory)
};

struct ContactsFile {
  std::string path;                          // where it was read from
  std::map<std::string, std::string> meta;   // "# key = value" lines
  std::vector<ContactRow> rows;
};

std::string contacts_csv_text(const ContactsFile& f);
// Throws InputError naming the file, line and column.
ContactsFile read_contacts_csv(const std::string& path);

}  // namespace dem2d
