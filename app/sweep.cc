#include "app/sweep.h"

#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <set>
#include <thread>

#include "app/pipeline.h"
#include "app/progress.h"

#include "core/csv.h"
#include "core/error.h"
#include "core/recording.h"
#include "core/file_io.h"
#include "core/rng.h"
#include "core/statistics.h"
#include "eval/metrics_json.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

// Sets the dotted `key` of `root` to `value`, making the sections on the way.
void SetDotted(YAML::Node root, const std::string& key, const YAML::Node& value) {
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node = root;
  std::string path;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (i ? "." : "") + parts[i];
    if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[parts[i]];
    if (!next.IsMap()) throw std::invalid_argument("'" + path + "' is not a section");
    node.reset(next);
  }
  node[parts.back()] = value;
}

// The claim on a point: an exclusive flock, released by the kernel when the last process holding
// its descriptor ends (flock works across the nodes of an NFS share on Linux). -1 when another
// process holds it.
int TryClaim(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0) throw core::RuntimeError(lock.string() + ": cannot open: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
  const int why = errno;
  ::close(fd);
  if (why == EWOULDBLOCK) return -1;
  throw core::RuntimeError(lock.string() + ": cannot lock: " + std::strerror(why));
}

// Blocks until nobody holds the claim, and lets it go again.
void WaitForClaim(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw core::RuntimeError(lock.string() + ": cannot open: " + std::strerror(errno));
  while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
  }
  ::close(fd);
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::vector<SweepPoint> ExpandSweep(const fs::path& file, const MemoryBudget& budget) {
  const Scenario base = LoadScenario(file, budget);
  return ExpandSweep(base, core::ReadFile(file, core::kMaxYamlBytes), file, budget);
}

std::vector<SweepPoint> ExpandSweep(const Scenario& base, const std::string& text, const fs::path& file,
                                    const MemoryBudget& budget) {
  YAML::Node root = core::LoadYaml(text, file.string());
  root.remove("sweep");
  if (!root["name"]) root["name"] = base.name;  // the stem names a point too
  size_t count = 1;
  for (const SweepAxis& axis : base.sweep) {
    count = count > kMaxSweepPoints / axis.values.size() ? kMaxSweepPoints + 1 : count * axis.values.size();
    if (count > kMaxSweepPoints) {
      throw core::InputError(core::Problem{file.string(), axis.line, axis.column, "sweep." + axis.key,
                                           "the sweep reaches more than " + std::to_string(kMaxSweepPoints) +
                                               " points here (the product of its lists' lengths); split it"});
    }
  }
  // Every combination, the first key slowest.
  std::vector<std::vector<size_t>> combos(1);
  for (const SweepAxis& axis : base.sweep) {
    std::vector<std::vector<size_t>> next;
    for (const auto& c : combos) {
      for (size_t i = 0; i < axis.values.size(); ++i) {
        next.push_back(c);
        next.back().push_back(i);
      }
    }
    combos = std::move(next);
  }
  std::vector<SweepPoint> points;
  std::vector<core::Problem> problems;
  std::map<std::string, bool> reported;               // one problem per axis value
  std::map<std::string, size_t> first_of;             // a point's id -> its index in `points`
  std::map<std::string, scenes::GroveSize> laid_out;  // groves (with their seed) whose layout passed
  std::vector<bool> read(base.sweep.size(), false);   // whether some point's run reads the axis's key
  for (const auto& combo : combos) {
    YAML::Node point = YAML::Clone(root);
    SweepPoint p;
    int fault_axis = -1;  // the axis whose value is at fault, when one is
    std::string fault;
    for (size_t a = 0; a < combo.size(); ++a) {
      const SweepAxis& axis = base.sweep[a];
      p.params.emplace_back(axis.key, axis.values[combo[a]]);
      if (fault_axis >= 0) continue;
      try {
        SetDotted(point, axis.key, YAML::Load(axis.values[combo[a]]));
      } catch (const std::exception& e) {
        fault_axis = static_cast<int>(a), fault = e.what();
      }
    }
    YAML::Emitter out;
    out << point;
    p.scenario_yaml = std::string(out.c_str()) + "\n";
    if (fault_axis < 0) {
      try {
        const Scenario s = ParseScenario(p.scenario_yaml, file.string());
        Scenario layout;  // the layout depends on the grove and the seed alone: once for each pair
        layout.grove = s.grove, layout.seed = s.seed;
        const std::string layout_key = ResolvedScenarioYaml(layout);
        const bool new_layout = !laid_out.contains(layout_key);
        scenes::GroveSize size = new_layout ? scenes::GroveSize{} : laid_out[layout_key];
        p.memory_bytes = CheckRunnable(s, p.scenario_yaml, file.string(), budget, &size, new_layout).peak_bytes();
        if (new_layout) laid_out.emplace(layout_key, size);
        p.pipeline = s.pipeline;
        for (size_t a = 0; a < base.sweep.size(); ++a) read[a] = read[a] || UnreadBecause(s, base.sweep[a].key).empty();
        char id[17];
        std::snprintf(id, sizeof(id), "%016llx", static_cast<unsigned long long>(core::Fnv1a64(ResolvedScenarioYaml(s))));
        p.id = id;
      } catch (const core::InputError& e) {
        // Blame the axis whose key the problem names (or a section of it), else the first.
        const core::Problem& first = e.problems().front();
        fault_axis = 0;
        for (size_t a = 0; a < base.sweep.size(); ++a) {
          const std::string& key = base.sweep[a].key;
          if (first.key == key || first.key.rfind(key + ".", 0) == 0 || key.rfind(first.key + ".", 0) == 0) {
            fault_axis = static_cast<int>(a);
          }
        }
        fault = (first.key.empty() || first.key == base.sweep[static_cast<size_t>(fault_axis)].key ? "" : first.key + ": ") +
                first.message;
      }
    }
    if (fault_axis >= 0) {
      const SweepAxis& axis = base.sweep[static_cast<size_t>(fault_axis)];
      const auto& [line, column] = axis.value_marks[combo[static_cast<size_t>(fault_axis)]];
      std::string message = fault;
      if (combo.size() > 1) {
        std::string where;
        for (const auto& [k, v] : p.params) where += (where.empty() ? "" : ", ") + k + "=" + v;
        message += " (at the point " + where + ")";
      }
      if (!reported[fault]) problems.push_back(core::Problem{file.string(), line, column, "sweep." + axis.key, message});
      reported[fault] = true;
      continue;
    }
    // Two values that make one scenario (1 twice, or 1 and 1.0) would run one point twice.
    const auto [same, fresh] = first_of.emplace(p.id, points.size());
    if (!fresh) {
      const SweepPoint& other = points[same->second];
      size_t a = 0;
      while (a + 1 < combo.size() && p.params[a].second == other.params[a].second) ++a;
      const SweepAxis& axis = base.sweep[a];
      const auto& [line, column] = axis.value_marks[combo[a]];
      const std::string message = "value " + p.params[a].second + " makes the same scenario as " + other.params[a].second +
                                  " (the point would run twice); list each value once";
      if (!reported[message]) problems.push_back(core::Problem{file.string(), line, column, "sweep." + axis.key, message});
      reported[message] = true;
      continue;
    }
    points.push_back(std::move(p));
  }
  for (size_t a = 0; problems.empty() && a < base.sweep.size(); ++a) {
    const SweepAxis& axis = base.sweep[a];
    if (read[a]) continue;
    std::string why = UnreadBecause(base, axis.key);
    if (why.empty()) why = "in none of the sweep's points";
    problems.push_back(core::Problem{file.string(), axis.line, axis.column, "sweep." + axis.key,
                                     "no point's run reads " + axis.key + " (" + why +
                                         "): every point would be the same run; enable what reads it or drop the key"});
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
  return points;
}

namespace {

// Every scalar of a YAML mapping by its dotted key (lists as flow text).
void FlattenYaml(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>* out) {
  if (node.IsMap()) {
    for (const auto& kv : node)
      FlattenYaml(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(), out);
    return;
  }
  YAML::Emitter text;
  text << YAML::Flow << node;
  (*out)[prefix] = text.c_str();
}

std::string AxesYaml(const std::vector<SweepAxis>& axes) {
  std::string text;
  for (const SweepAxis& axis : axes) {
    text += core::YamlQuoted(axis.key) + ": [";
    for (size_t i = 0; i < axis.values.size(); ++i) text += (i ? ", " : "") + axis.values[i];
    text += "]\n";
  }
  return text;
}

}  // namespace

void AdoptSweepFolder(const fs::path& sweep_dir, const Scenario& scenario, const std::vector<SweepPoint>& points) {
  const fs::path base_file = sweep_dir / ".inputs" / "base.yaml", axes_file = sweep_dir / ".inputs" / "axes.yaml";
  const auto refuse = [&](const std::string& why) {
    return core::InputError(core::Problem{sweep_dir.string(), 0, 0, "", why + "; choose another --out or remove it"});
  };
  const std::string base = ResolvedScenarioYaml(scenario), axes = AxesYaml(scenario.sweep);
  std::error_code ec;
  if (fs::is_regular_file(base_file, ec) && fs::is_regular_file(axes_file, ec)) {
    std::map<std::string, std::string> was, is;
    FlattenYaml(core::LoadYaml(core::ReadFile(base_file, core::kMaxYamlBytes), base_file.string()), "", &was);
    FlattenYaml(core::LoadYaml(base, "scenario"), "", &is);
    for (const auto& [key, value] : is) {
      const auto it = was.find(key);
      if (key != "version" && (it == was.end() || it->second != value)) {
        throw refuse("holds a sweep of another scenario (" + key + " is " + (it == was.end() ? "not set" : it->second) +
                     " there, " + value + " here)");
      }
    }
    const YAML::Node old_axes = core::LoadYaml(core::ReadFile(axes_file, core::kMaxYamlBytes), axes_file.string());
    std::string old_keys, new_keys;
    for (const auto& kv : old_axes) old_keys += (old_keys.empty() ? "" : ", ") + kv.first.Scalar();
    for (const SweepAxis& axis : scenario.sweep) new_keys += (new_keys.empty() ? "" : ", ") + axis.key;
    if (old_keys != new_keys) throw refuse("holds another sweep (it varies " + old_keys + "; this one varies " + new_keys + ")");
    for (const SweepAxis& axis : scenario.sweep) {
      for (const YAML::Node& value : old_axes[axis.key]) {
        YAML::Emitter text;
        text << YAML::Flow << value;
        if (std::find(axis.values.begin(), axis.values.end(), std::string(text.c_str())) == axis.values.end()) {
          throw refuse("holds another sweep (its " + axis.key + " takes " + text.c_str() + ", which this one does not)");
        }
      }
    }
  } else if (fs::exists(sweep_dir, ec) && !fs::is_empty(sweep_dir, ec)) {
    // A folder of an earlier sweep that did not record itself: its summary must list only our points.
    const fs::path summary = sweep_dir / "summary.csv";
    if (!fs::is_directory(sweep_dir / ".inputs", ec)) throw refuse("is not empty and holds no sweep");
    if (fs::is_regular_file(summary, ec)) {
      const core::CsvTable table = core::ReadCsv(summary);
      for (const auto& row : table.rows) {
        const bool ours = std::any_of(points.begin(), points.end(), [&](const SweepPoint& p) { return p.id == row[0]; });
        if (!ours) throw refuse("holds another sweep (its point " + row[0] + " is not one of this sweep's)");
      }
    }
  }
  core::WriteFileAtomic(base_file, base);
  core::WriteFileAtomic(axes_file, axes);
}

bool PointDone(const fs::path& point_dir, const PipelineOptions& pipeline) {
  const fs::path file = core::PathOf(point_dir, core::files::kMetrics);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  std::vector<std::string> written;
  try {
    written = eval::MetricsTopKeys(core::ReadFile(file), file.string());
  } catch (const core::InputError&) {
    return false;  // not metrics.json as a run writes it
  }
  const std::vector<std::string> expected = StageSections(pipeline, point_dir);
  if (expected.empty()) return false;  // a run that measures nothing writes no metrics.json
  for (const std::string& section : expected) {
    if (std::find(written.begin(), written.end(), section) == written.end()) return false;
  }
  return true;
}

void WriteSweepSummary(const std::vector<SweepPoint>& points, const fs::path& sweep_dir) {
  std::vector<std::string> metric_keys;
  std::map<std::string, bool> known;
  std::vector<std::map<std::string, std::string>> rows;
  for (const SweepPoint& p : points) {
    std::map<std::string, std::string> row;
    const fs::path metrics = core::PathOf(sweep_dir / p.id, core::files::kMetrics);
    if (PointDone(sweep_dir / p.id, p.pipeline)) {
      for (const auto& [key, value] : eval::FlattenMetrics(core::ReadFile(metrics), metrics.string())) {
        if (!known[key]) metric_keys.push_back(key), known[key] = true;
        row[key] = value;
      }
    }
    rows.push_back(std::move(row));
  }
  std::string text = "point,status";
  const std::vector<std::pair<std::string, std::string>> no_params;
  const auto& params = points.empty() ? no_params : points.front().params;
  for (const auto& [key, value] : params) text += "," + CsvField(key);
  for (const std::string& key : metric_keys) text += "," + CsvField(key);
  text += "\n";
  for (size_t i = 0; i < points.size(); ++i) {
    text += points[i].id + (PointDone(sweep_dir / points[i].id, points[i].pipeline) ? ",done" : ",missing");
    for (const auto& [key, value] : points[i].params) text += "," + CsvField(value);
    for (const std::string& key : metric_keys) {
      const auto it = rows[i].find(key);
      text += "," + (it == rows[i].end() ? std::string() : CsvField(it->second));
    }
    text += "\n";
  }
  core::WriteFileAtomic(sweep_dir / "summary.csv", text);
  const std::string by_seed = SeedSummaryCsv(points, rows, metric_keys);
  if (!by_seed.empty()) core::WriteFileAtomic(sweep_dir / "summary_by_seed.csv", by_seed);
}

std::string SeedSummaryCsv(const std::vector<SweepPoint>& points, const std::vector<std::map<std::string, std::string>>& rows,
                           const std::vector<std::string>& metric_keys) {
  if (points.empty()) return "";
  const auto& params = points.front().params;
  const auto seed = std::find_if(params.begin(), params.end(), [](const auto& kv) { return kv.first == "seed"; });
  if (seed == params.end()) return "";
  const size_t seed_index = static_cast<size_t>(seed - params.begin());
  // The groups: the other parameters' values, in first-seen order.
  std::vector<std::vector<std::string>> groups;
  std::map<std::vector<std::string>, std::vector<size_t>> members;
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> key;
    for (size_t a = 0; a < points[i].params.size(); ++a) {
      if (a != seed_index) key.push_back(points[i].params[a].second);
    }
    auto [it, fresh] = members.try_emplace(key);
    if (fresh) groups.push_back(key);
    if (!rows[i].empty()) it->second.push_back(i);
  }
  // Numeric metrics only (a front end's name, a status, is not averaged); a null (not measured)
  // is left out of its metric's n, like a point not done.
  const auto measured = [](const std::map<std::string, std::string>& row, const std::string& key) -> const std::string* {
    const auto it = row.find(key);
    return it == row.end() || it->second.empty() || it->second == "null" ? nullptr : &it->second;
  };
  std::vector<std::string> numeric;
  for (const std::string& key : metric_keys) {
    bool any = false, all = true;
    for (const auto& row : rows) {
      const std::string* value = measured(row, key);
      if (!value) continue;
      char* end = nullptr;
      std::strtod(value->c_str(), &end);
      any = true, all = all && end && *end == '\0';
    }
    if (any && all) numeric.push_back(key);
  }
  std::string text;
  for (size_t a = 0; a < params.size(); ++a) {
    if (a != seed_index) text += CsvField(params[a].first) + ",";
  }
  text += "seeds";
  for (const std::string& key : numeric)
    text += "," + CsvField(key + ".mean") + "," + CsvField(key + ".ci95") + "," + CsvField(key + ".n");
  text += "\n";
  char number[64];
  for (const auto& group : groups) {
    for (const std::string& v : group) text += CsvField(v) + ",";
    const std::vector<size_t>& in = members[group];
    text += std::to_string(in.size());
    for (const std::string& key : numeric) {
      std::vector<double> x;
      for (size_t i : in) {
        if (const std::string* value = measured(rows[i], key)) x.push_back(std::strtod(value->c_str(), nullptr));
      }
      const std::optional<core::MeanInterval> m = core::TryMeanInterval(x);
      text += ",";
      if (m) std::snprintf(number, sizeof(number), "%.17g", m->mean), text += number;
      text += ",";
      if (m && m->ci95) std::snprintf(number, sizeof(number), "%.17g", *m->ci95), text += number;
      text += "," + std::to_string(x.size());
    }
    text += "\n";
  }
  return text;
}

std::vector<std::string> PointCommand(const std::string& program, const fs::path& sweep_dir, const std::string& id) {
  return {program, "run", (sweep_dir / ".inputs" / (id + ".yaml")).string(), "--out", (sweep_dir / id).string()};
}

SweepReport RunSweep(const std::vector<SweepPoint>& points, const fs::path& sweep_dir, int jobs, const std::string& program,
                     bool write_summary) {
  SweepReport report;
  report.points = static_cast<int>(points.size());
  fs::create_directories(sweep_dir / ".inputs");
  fs::create_directories(sweep_dir / ".claims");
  fs::create_directories(sweep_dir / "logs");
  core::RemoveDeadStaging(sweep_dir);  // the points' of killed runs
  std::deque<const SweepPoint*> queue;
  for (const SweepPoint& p : points) {
    if (PointDone(sweep_dir / p.id, p.pipeline)) {
      ++report.already_done;
      continue;
    }
    core::WriteFileAtomic(sweep_dir / ".inputs" / (p.id + ".yaml"), p.scenario_yaml);
    if (std::find_if(queue.begin(), queue.end(), [&](const SweepPoint* q) { return q->id == p.id; }) == queue.end()) {
      queue.push_back(&p);
    }
  }
  // Each process renders with its share of the cores unless the user chose (llvmpipe's threads).
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::string render_threads = std::to_string(std::max(1u, cores / static_cast<unsigned>(std::max(1, jobs))));
  const int total = static_cast<int>(queue.size());
  std::map<pid_t, const SweepPoint*> running;
  std::vector<const SweepPoint*> held_elsewhere;  // claimed by another runner when we came to them
  Progress progress("grove sweep: " + sweep_dir.string());
  int finished = 0;
  progress.Update("points run", 0, total);
  const auto claim_path = [&](const SweepPoint& p) { return sweep_dir / ".claims" / (p.id + ".lock"); };
  while (!queue.empty() || !running.empty() || !held_elsewhere.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < jobs) {
      const SweepPoint* p = queue.front();
      queue.pop_front();
      const int claim = TryClaim(claim_path(*p));
      if (claim < 0) {
        held_elsewhere.push_back(p);
        continue;
      }
      if (PointDone(sweep_dir / p->id, p->pipeline)) {  // finished by another runner before we claimed it
        ::close(claim);
        ++report.by_others;
        progress.Update("points run", ++finished, total);
        continue;
      }
      // Under the claim nobody else works on the point: a folder there unfinished was left by a
      // killed run (its staging folder goes with the next RemoveDeadStaging, as it proves it dead).
      fs::remove_all(sweep_dir / p->id);
      const std::vector<std::string> command = PointCommand(program, sweep_dir, p->id);
      const std::string log = (sweep_dir / "logs" / (p->id + ".log")).string();
      const pid_t pid = ::fork();
      if (pid < 0) throw core::RuntimeError("grove sweep: cannot start a process");
      if (pid == 0) {  // keeps the claim's descriptor open through exec: the point's process holds it
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) ::dup2(fd, STDOUT_FILENO), ::dup2(fd, STDERR_FILENO), ::close(fd);
        ::setenv("LP_NUM_THREADS", render_threads.c_str(), /*overwrite=*/0);
        std::vector<char*> argv;
        for (const std::string& a : command) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(program.c_str(), argv.data());
        ::_exit(127);
      }
      ::close(claim);
      running[pid] = p;
    }
    if (running.empty()) {
      if (held_elsewhere.empty()) break;
      // Only points another runner holds are left: wait until it lets one go, then look again
      // (it finished the point, or it was killed and the point is ours to run).
      const SweepPoint* p = held_elsewhere.front();
      held_elsewhere.erase(held_elsewhere.begin());
      WaitForClaim(claim_path(*p));
      queue.push_back(p);
      continue;
    }
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepPoint* p = it->second;
    running.erase(it);
    ++report.ran;
    const bool exited_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!exited_ok || !PointDone(sweep_dir / p->id, p->pipeline)) {
      ++report.failed;
      const std::string why = !WIFEXITED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                              : !exited_ok       ? "exit code " + std::to_string(WEXITSTATUS(status))
                                                 : "wrote no metrics.json (no pipeline stage enabled?)";
      report.failures.push_back(p->id + ": " + why + " (see logs/" + p->id + ".log)");
    }
    progress.Update("points run", ++finished, total);
  }
  progress.Done();
  if (write_summary) WriteSweepSummary(points, sweep_dir);
  return report;
}

}  // namespace grove::app
