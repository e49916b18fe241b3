// The service's schedules: occurrences of PROJECT/schedule.yaml's entries
// become missions (exactly once: the store records each occurrence in the
// same transaction as its mission), the ones due while the service was down
// follow their entry's after_downtime policy, and the entries are edited
// through the API (docs/service.md, "Schedules").
#include <algorithm>

#include "service/arbiter.h"
#include "service/service.h"
#include "service/store.h"

namespace optio::service {

namespace {

constexpr const char* HORIZON_KEY = "schedule_horizon";
constexpr std::int64_t DAY_MS = 24LL * 60 * 60 * 1000;

Diagnostic schedule_error(std::string code, std::string message, std::string where = {}) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.message = std::move(message);
    diagnostic.span.file = std::move(where);
    return diagnostic;
}

std::string minutes_late(std::int64_t ms) {
    const auto minutes = ms / 60'000;
    return minutes < 1 ? "under a minute" : std::to_string(minutes) + " min";
}

}  // namespace

void Service::open_schedule_locked() {
    for (const auto& stored : store_->occurrences())
        handled_[{stored.entry, stored.at}] = {stored.state, stored.mission};
    const auto horizon = store_->meta(HORIZON_KEY);
    try {
        schedule_horizon_ = horizon.empty() ? up_since_ : std::stoll(horizon);
    } catch (const std::exception&) {
        schedule_horizon_ = up_since_;
        emit_locked("warning", 0, {},
                    "the store's schedule horizon '" + horizon + "' is damaged; starting from now");
    }
    // The first start: what came before is not the schedule's to run.
    if (horizon.empty()) store_->set_meta(HORIZON_KEY, std::to_string(schedule_horizon_));
    arm_schedule_timer_locked();
}

std::string Service::when_text_locked(const ScheduleEntry& entry, Time at) const {
    const auto& name = schedule_.zone_of(entry);
    auto zone = calendar::TimeZone::find(name);
    return zone.ok() ? zone->clock_text(at) + " " + name : clock_text(at) + " UTC";
}

void Service::review_schedule_locked(Time at, bool force_horizon) {
    if (at <= schedule_horizon_ && !force_horizon) return;
    at = std::max(at, schedule_horizon_);
    const Time from = std::max(schedule_horizon_ + 1, at - MAX_WINDOW_DAYS * DAY_MS);
    bool handled = false;
    for (const auto& occurrence : occurrences(schedule_, from, at + 1)) {
        if (occurrence.excepted || handled_.count({occurrence.entry, occurrence.at})) continue;
        handled = true;
        const auto* entry = schedule_.find(occurrence.entry);
        if (!entry) continue;
        if (occurrence.at >= up_since_) {
            create_scheduled_locked(*entry, occurrence.at, {});
            continue;
        }
        // Due while the service was down.
        const auto late = at - occurrence.at;
        if (entry->after_downtime == AfterDowntime::late && late <= entry->late_ms) {
            create_scheduled_locked(*entry, occurrence.at,
                                    " late: the service was down when it was due; it runs " +
                                        minutes_late(late) + " late (after_downtime: late " +
                                        minutes_late(entry->late_ms) + ")");
        } else if (entry->after_downtime == AfterDowntime::late) {
            skip_scheduled_locked(*entry, occurrence.at,
                                  "the service was down when it was due and it is " + minutes_late(late) +
                                      " late, past its window (after_downtime: late " +
                                      minutes_late(entry->late_ms) + ")");
        } else {
            skip_scheduled_locked(*entry, occurrence.at,
                                  "the service was down when it was due (after_downtime: skip)");
        }
    }
    schedule_horizon_ = at;
    // Stored when it matters: occurrences were handled (each is also in the occurrences table), or the
    // schedule is edited. A horizon stored late only makes a restart look again at occurrences handled.
    if (handled || force_horizon) store_->set_meta(HORIZON_KEY, std::to_string(at));
    arm_schedule_timer_locked();
}

void Service::create_scheduled_locked(const ScheduleEntry& entry, Time at, const std::string& note) {
    if (!entry.request.robot.empty() && !serves_locked(entry.request.robot)) {
        skip_scheduled_locked(entry, at, "no robot named '" + entry.request.robot + "' is served");
        return;
    }
    MissionRecord mission;
    mission.id = next_id_++;
    mission.request = entry.request;
    mission.request.earliest_start = at;
    if (entry.deadline_ms) mission.request.deadline = at + *entry.deadline_ms;
    mission.priority = entry.request.priority.value_or(config_.policy_of(entry.request.use_case).priority);
    mission.label = label_of_locked(entry.request);
    mission.estimate_ms = estimate_of(entry.request.use_case);
    mission.accepted_at = now();
    mission.schedule_entry = entry.id;
    store_->save_scheduled(mission, at);
    handled_[{entry.id, at}] = {"created", mission.id};
    missions_[mission.id] = mission;
    arm_timers_locked(mission);
    std::string deadline =
        mission.request.deadline ? ", deadline " + when_text_locked(entry, *mission.request.deadline) : "";
    emit_locked("scheduled", mission.id, entry.request.robot,
                "scheduled " + mission.label + " for " + when_text_locked(entry, at) + " (entry " + entry.id +
                    ", priority " + std::to_string(mission.priority) + deadline + ")" + note);
    review_locked();
}

void Service::skip_scheduled_locked(const ScheduleEntry& entry, Time at, const std::string& why) {
    store_->save_skipped(entry.id, at);
    handled_[{entry.id, at}] = {"skipped", 0};
    emit_locked("skipped", 0, entry.request.robot,
                "skipped " + label_of_locked(entry.request) + " of " + when_text_locked(entry, at) +
                    " (entry " + entry.id + "): " + why);
}

void Service::arm_schedule_timer_locked() {
    next_due_ = next_occurrence(schedule_, std::max(now(), schedule_horizon_));
    if (!next_due_ || (schedule_timer_at_ > now() && schedule_timer_at_ <= *next_due_)) return;
    schedule_timer_at_ = *next_due_;
    timers_.push_back(clock_.call_at(robot::Millis(*next_due_ - options_.epoch), [this] {
        {
            std::lock_guard lock(mutex_);
            review_schedule_locked(now());
        }
        changed_.notify_all();
        deliver();
    }));
}

ScheduleView Service::schedule(std::optional<Time> from, std::optional<Time> to) const {
    std::lock_guard lock(mutex_);
    ScheduleView view{schedule_.timezone, schedule_.entries, {}};
    if (!from || !to) {
        auto zone = calendar::TimeZone::find(schedule_.timezone);
        const auto today = zone.ok() ? zone->date_of(now()) : calendar::CivilDate{};
        if (!from) from = zone.ok() ? zone->to_utc(today, 0) : now() - now() % DAY_MS;
        if (!to) to = zone.ok() ? zone->to_utc(calendar::add_days(today, 1), 0) : *from + DAY_MS;
    }
    for (const auto& occurrence : occurrences(schedule_, *from, *to)) {
        const auto* entry = schedule_.find(occurrence.entry);
        ScheduledOccurrence out{occurrence.entry,
                                occurrence.at,
                                entry->request.use_case,
                                label_of_locked(entry->request),
                                entry->request.robot,
                                0,
                                "upcoming"};
        if (occurrence.excepted) {
            out.state = "excepted";
        } else if (const auto it = handled_.find({occurrence.entry, occurrence.at}); it != handled_.end()) {
            out.state = it->second.first;
            out.mission = it->second.second;
            if (const auto mission = missions_.find(out.mission); mission != missions_.end()) {
                out.label = mission->second.label;
                if (!mission->second.robot.empty()) out.robot = mission->second.robot;
            }
        } else if (occurrence.at <= schedule_horizon_) {
            continue;  // before the entry existed or the service first ran
        }
        view.occurrences.push_back(std::move(out));
    }
    return view;
}

Result<ScheduleEntry> Service::checked_entry(ScheduleEntry entry) {
    if (!entry.timezone.empty()) {
        auto zone = calendar::TimeZone::find(entry.timezone);
        if (!zone.ok()) {
            auto diagnostic = zone.diagnostics().items().front();
            diagnostic.span.file = "$.timezone";
            return diagnostic;
        }
    }
    if (!entry.at_minute && !entry.once)
        return schedule_error("schedule.bad-when",
                              "$.at: missing: 'at' (a local time) or 'once' (a time with its zone)", "$.at");
    auto checked = check(entry.request);
    if (!checked.ok()) return checked.diagnostics();
    return entry;
}

Result<ScheduleEntry> Service::save_schedule_locked(Schedule schedule, const ScheduleEntry& changed,
                                                    const std::string& verb) {
    auto written = write_schedule(schedule_path_, schedule);
    if (!written.ok()) return written.diagnostics();
    // What came due under the old schedule is handled by it; the new one counts from now.
    review_schedule_locked(now(), true);
    schedule_ = std::move(schedule);
    emit_locked("schedule", 0, changed.request.robot,
                "schedule entry " + changed.id + " " + verb + ": " + changed.request.use_case + " " +
                    describe(schedule_, changed));
    arm_schedule_timer_locked();
    return changed;
}

Result<ScheduleEntry> Service::add_schedule_entry(ScheduleEntry entry) {
    auto checked = checked_entry(std::move(entry));
    if (!checked.ok()) return checked;
    Result<ScheduleEntry> result = checked;
    {
        std::lock_guard lock(mutex_);
        auto added = std::move(checked).value();
        if (added.id.empty()) {
            for (int n = 1; added.id.empty() || schedule_.find(added.id); ++n)
                added.id = added.request.use_case + "-" + std::to_string(n);
        } else if (schedule_.find(added.id)) {
            return schedule_error("schedule.duplicate-id", "an entry '" + added.id + "' exists already",
                                  "$.id");
        }
        if (schedule_.entries.size() >= MAX_SCHEDULE_ENTRIES)
            return schedule_error(
                "schedule.shape",
                "the schedule holds " + std::to_string(MAX_SCHEDULE_ENTRIES) + " entries already");
        auto schedule = schedule_;
        schedule.entries.push_back(added);
        result = save_schedule_locked(std::move(schedule), added, "added");
    }
    changed_.notify_all();
    deliver();
    return result;
}

Result<ScheduleEntry> Service::edit_entry_locked(const std::string& id, const ScheduleEntry* replacement) {
    auto schedule = schedule_;
    const auto it = std::find_if(schedule.entries.begin(), schedule.entries.end(),
                                 [&](const auto& item) { return item.id == id; });
    if (it == schedule.entries.end())
        return schedule_error("schedule.unknown-entry", "no schedule entry '" + id + "'");
    const auto changed = replacement ? *replacement : *it;
    if (replacement) {
        *it = *replacement;
    } else {
        schedule.entries.erase(it);
    }
    return save_schedule_locked(std::move(schedule), changed, replacement ? "changed" : "removed");
}

Result<ScheduleEntry> Service::replace_schedule_entry(const std::string& id, ScheduleEntry entry) {
    if (!entry.id.empty() && entry.id != id)
        return schedule_error("schedule.bad-id",
                              "$.id: the body names entry '" + entry.id + "', the path '" + id + "'", "$.id");
    entry.id = id;
    auto checked = checked_entry(std::move(entry));
    if (!checked.ok()) return checked;
    Result<ScheduleEntry> result = checked;
    {
        std::lock_guard lock(mutex_);
        result = edit_entry_locked(id, &*checked);
    }
    changed_.notify_all();
    deliver();
    return result;
}

Result<std::string> Service::remove_schedule_entry(const std::string& id) {
    Result<ScheduleEntry> removed = ScheduleEntry{};
    {
        std::lock_guard lock(mutex_);
        removed = edit_entry_locked(id, nullptr);
    }
    if (!removed.ok()) return removed.diagnostics();
    changed_.notify_all();
    deliver();
    return id;
}

}  // namespace optio::service
