// `scanforge clean --survey=ID --polygon=...|--list|--undo=VERSION`: a survey's cleaning records
// (common/survey/README.md), through the gateway or offline on a data directory.
#include <cstdio>
#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/time/time.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/util/numbers.h"
#include "tools/cli/cleaning_client.h"
#include "tools/cli/commands.h"
#include "tools/cli/table.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "clean";

absl::Status ParsePolygon(absl::string_view text, v1::CleanRegionRequest* request) {
  int index = 0;
  for (absl::string_view vertex : absl::StrSplit(text, ';', absl::SkipWhitespace())) {
    const std::vector<absl::string_view> xy = absl::StrSplit(vertex, ',');
    v1::Point2* point = request->add_polygon();
    double x, y;
    if (xy.size() != 2 || !ParseNumber(xy[0], &x) || !ParseNumber(xy[1], &y)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--polygon: vertex ", index, " '", vertex, "' is not x,y"));
    }
    point->set_x(x);
    point->set_y(y);
    ++index;
  }
  return absl::OkStatus();
}

// An optional height: empty leaves the side unbounded.
absl::Status ParseHeight(absl::string_view flag, const std::string& text, double* out,
                         bool* given) {
  *given = !text.empty();
  if (*given && !ParseNumber(text, out)) {
    return absl::InvalidArgumentError(absl::StrCat("--", flag, ": '", text, "' is not a number"));
  }
  return absl::OkStatus();
}

std::string Height(const v1::CleaningRecord& record) {
  auto bound = [](bool has, double value) { return has ? absl::StrCat(value) : std::string(); };
  const std::string range = absl::StrCat(bound(record.has_z_min(), record.z_min()), "..",
                                         bound(record.has_z_max(), record.z_max()));
  return record.relative_to_floor() ? absl::StrCat(range, " above floor") : range;
}

std::string Polygon(const v1::CleaningRecord& record) {
  return absl::StrJoin(record.polygon(), ";", [](std::string* out, const v1::Point2& p) {
    absl::StrAppend(out, p.x(), ",", p.y());
  });
}

void PrintRecords(const v1::ListCleaningsResponse& list) {
  Table table({"VERSION", "ID", "ACTION", "STATE", "Z", "POLYGON", "BY", "AT", "NOTE"});
  for (const v1::CleaningRecord& record : list.records()) {
    table.AddRow({absl::StrCat(record.version()), record.id(),
                  record.action() == v1::CleaningRecord::KEEP ? "KEEP" : "REMOVE",
                  record.undone() ? "undone" : "active", Height(record), Polygon(record),
                  record.created_by(),
                  absl::FormatTime("%Y-%m-%dT%H:%M:%SZ", absl::FromUnixMillis(record.created_ms()),
                                   absl::UTCTimeZone()),
                  record.note()});
  }
  std::fputs(table.Render().c_str(), stdout);
}

std::string Counted(const v1::CleaningCount& count) {
  return absl::StrCat(count.points_inside(), " points inside, ", count.points_changed(),
                      " changed");
}

}  // namespace

int RunCleanCommand(int argc, char** argv) {
  std::string survey_id, polygon, z_min, z_max, note, data_dir;
  const char* user = std::getenv("USER");
  std::string author = user != nullptr ? user : "";
  bool relative = false, keep = false, list = false, history = false, preview = false;
  int64_t undo = 0;
  ConnectionFlags connection;
  FlagSet flags(
      {.name = "scanforge clean",
       .summary = "cleans a region of a survey by hand, undoes or lists its cleanings.",
       .usage = "--survey=ID (--polygon=\"x,y;x,y;...\" [--z_min=Z] [--z_max=Z] "
                "[--relative_to_floor] [--keep] [--note=TEXT] [--preview] | --list [--history] | "
                "--undo=VERSION) [--data_dir=DIR | connection flags]",
       .details =
           "A cleaning is a versioned record: every later job (ground, floorplan, collision) and "
           "export read the survey without the points it removes. The newest cleaning holding a "
           "point decides it; --keep protects points from older cleanings and from the moving "
           "objects the floor plan found. Nothing is deleted: --undo writes a new version.\n"
           "Prints the record's version, id and counts; --list prints a table.",
       .example = "scanforge clean --survey=s0123 --polygon=\"2,3;6,3;6,5;2,5\" --z_max=1.8 "
                  "--relative_to_floor --note=\"pallets\""});
  flags.Add("survey", &survey_id, "Survey to edit.");
  flags.Add("polygon", &polygon, "Region in xy, world metres: x,y;x,y;... (3 vertices or more).");
  flags.Add("z_min", &z_min, "Lowest height of the region (default: unbounded).");
  flags.Add("z_max", &z_max, "Highest height of the region (default: unbounded).");
  flags.Add("relative_to_floor", &relative,
            "Heights above the floor f_g of the survey's newest ground result.");
  flags.Add("keep", &keep, "Keep the points in the region instead of removing them.");
  flags.Add("note", &note, "Why (kept with the record).");
  flags.Add("author", &author, "Who, as kept with the record (default: $USER).");
  flags.Add("preview", &preview, "Count what the region would change, writing nothing.");
  flags.Add("list", &list, "List the survey's cleanings, each in its current state.");
  flags.Add("history", &history, "With --list: every version in order.");
  flags.Add("undo", &undo, "Undo the cleaning that has this version.");
  flags.Group("Offline");
  flags.Add("data_dir", &data_dir,
            "Edit this data directory directly (while no server holds it) instead of calling the "
            "gateway.");
  AddConnectionFlags(flags, &connection);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return UsageError(kCommand, "takes no arguments");
  if (survey_id.empty()) return UsageError(kCommand, "--survey is required");
  if ((!polygon.empty()) + list + (undo != 0) != 1) {
    return UsageError(kCommand, "give one of --polygon, --list and --undo");
  }

  v1::CleanRegionRequest request;
  if (!polygon.empty()) {
    double value;
    bool given;
    for (absl::Status s :
         {ParsePolygon(polygon, &request), ParseHeight("z_min", z_min, &value, &given)}) {
      if (!s.ok()) return UsageError(kCommand, s.message());
    }
    if (given) request.set_z_min(value);
    if (absl::Status s = ParseHeight("z_max", z_max, &value, &given); !s.ok()) {
      return UsageError(kCommand, s.message());
    }
    if (given) request.set_z_max(value);
  }
  absl::StatusOr<std::unique_ptr<CleaningClient>> client =
      data_dir.empty() ? RemoteCleaningClient(connection) : LocalCleaningClient(data_dir);
  if (!client.ok()) return Fail(kCommand, client.status());

  if (list) {
    v1::ListCleaningsRequest query;
    query.set_survey_id(survey_id);
    query.set_history(history);
    absl::StatusOr<v1::ListCleaningsResponse> records = (*client)->List(query);
    if (!records.ok()) return Fail(kCommand, records.status());
    PrintRecords(*records);
    return 0;
  }
  if (undo != 0) {
    v1::UndoCleaningRequest undo_request;
    undo_request.set_survey_id(survey_id);
    undo_request.set_version(undo);
    undo_request.set_author(author);
    absl::StatusOr<v1::UndoCleaningResponse> undone = (*client)->Undo(undo_request);
    if (!undone.ok()) return Fail(kCommand, undone.status());
    std::printf("%lld\t%s\tundone\t%s\n", static_cast<long long>(undone->record().version()),
                undone->record().id().c_str(), Counted(undone->count()).c_str());
    return 0;
  }
  request.set_survey_id(survey_id);
  request.set_relative_to_floor(relative);
  request.set_action(keep ? v1::CleaningRecord::KEEP : v1::CleaningRecord::REMOVE);
  request.set_note(note);
  request.set_author(author);
  if (preview) {
    absl::StatusOr<v1::PreviewCleaningResponse> counted = (*client)->Preview(request);
    if (!counted.ok()) return Fail(kCommand, counted.status());
    std::printf("preview\t%s\n", Counted(counted->count()).c_str());
    return 0;
  }
  absl::StatusOr<v1::CleanRegionResponse> cleaned = (*client)->Clean(request);
  if (!cleaned.ok()) return Fail(kCommand, cleaned.status());
  std::printf("%lld\t%s\t%s\t%s\n", static_cast<long long>(cleaned->record().version()),
              cleaned->record().id().c_str(), keep ? "KEEP" : "REMOVE",
              Counted(cleaned->count()).c_str());
  return 0;
}

}  // namespace scanforge::cli
