#include "sim/csv_schema.hpp"

namespace biped9::sim {
namespace {

using Group = std::span<const CsvColumn>;

// Every column of the schema, group by group.
constexpr std::array<Group, 11> kGroups = {
    Group(&kTimeColumn, 1), Group(&kPhaseColumn, 1), Group(kQColumns),    Group(kQdColumns),
    Group(kTauColumns),     Group(kWrenchColumns),   Group(kComColumns),  Group(kDiagnosticColumns),
    Group(kFootColumns),    Group(kPushColumns),     Group(kTorsoColumns)};

std::optional<CsvColumn> find_exact(std::string_view name) {
  for (Group group : kGroups)
    for (const CsvColumn& c : group)
      if (c.name == name) return c;
  for (const CsvColumn& c : kRagdollErrorColumns)
    if (c.name == name) return c;
  if (name == kWrenchBeforeSwitchColumn.name) return kWrenchBeforeSwitchColumn;
  return std::nullopt;
}

std::vector<std::string> names_of(std::initializer_list<Group> groups) {
  std::vector<std::string> out;
  for (Group group : groups) append_names(out, group);
  return out;
}

}  // namespace

void append_names(std::vector<std::string>& columns, std::span<const CsvColumn> group,
                  std::string_view suffix) {
  for (const CsvColumn& c : group) columns.push_back(std::string(c.name) + std::string(suffix));
}

std::vector<std::string> run_columns() {
  return names_of({Group(&kTimeColumn, 1), Group(&kPhaseColumn, 1), kQColumns, kQdColumns,
                   kTauColumns, kWrenchColumns, kComColumns, kDiagnosticColumns, kFootColumns,
                   kPushColumns});
}

std::vector<std::string> torso_columns() {
  return names_of({Group(&kTimeColumn, 1), kTorsoColumns});
}

std::vector<std::string> mujoco_residual_columns() {
  std::vector<std::string> out = names_of({Group(&kTimeColumn, 1), Group(&kPhaseColumn, 1)});
  append_names(out, kQColumns, "_residual");
  return out;
}

std::vector<std::string> compare_columns() {
  std::vector<std::string> out = names_of({Group(&kTimeColumn, 1), kQColumns});
  append_names(out, kQColumns, kBox2dSuffix);
  append_names(out, kComColumns);
  append_names(out, kComColumns, kBox2dSuffix);
  append_names(out, kWrenchColumns);
  append_names(out, kWrenchColumns, kBox2dSuffix);
  append_names(out, Group(&kPhaseColumn, 1));
  out.push_back("drift" + std::string(kBox2dSuffix));
  append_names(out, Group(&kWrenchBeforeSwitchColumn, 1));
  return out;
}

std::vector<std::string> ragdoll_columns() {
  return names_of({Group(&kTimeColumn, 1), Group(&kPhaseColumn, 1), kQColumns, kWrenchColumns,
                   kComColumns, kRagdollErrorColumns});
}

std::optional<CsvColumn> find_column(std::string_view name) {
  if (const std::optional<CsvColumn> c = find_exact(name)) return c;
  if (name.size() > kBox2dSuffix.size() && name.ends_with(kBox2dSuffix))
    return find_exact(name.substr(0, name.size() - kBox2dSuffix.size()));
  return std::nullopt;
}

}  // namespace biped9::sim
