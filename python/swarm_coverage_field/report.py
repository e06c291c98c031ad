"""The field figures of a run report (issue 12): the coverage node's report (interfaces.md) with a "field" object
added, written atomically. Nothing of the coverage report is changed."""
import json
import os
import tempfile


def field_figures(sessions, ended_by):
    """{"ended_by":, "vehicles_lost":, "datagrams_received":, "dropped": {cause: n}, "vehicles": [...]}."""
    vehicles, dropped, received, lost = [], {}, 0, 0
    for s in sessions:
        figures = s.link.link_figures()
        received += figures['datagrams']
        for cause, n in figures['dropped'].items():
            dropped[cause] = dropped.get(cause, 0) + n
        was_lost = s.lost_at is not None
        lost += 1 if was_lost else 0
        vehicles.append({'robot': s.config.robot, 'sysid': s.config.sysid, 'url': s.config.url,
                         'autopilot': s.config.autopilot, 'phase': s.phase, 'lost': was_lost,
                         'error': s.error, 'refused_targets': s.refused_targets, 'setpoints_sent': s.setpoints_sent, 'end_action': s.end_result,
                         'link': figures, 'events': s.events})
    return {'ended_by': ended_by, 'vehicles_lost': lost, 'datagrams_received': received, 'dropped': dropped,
            'vehicles': vehicles}


def write_json_atomically(path, document):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix='.field_report_', dir=folder)
    try:
        with os.fdopen(fd, 'w') as f:
            json.dump(document, f, indent=1)
            f.write('\n')
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def failure_report(frame, algorithm, robots, reason):
    """A report for a run the field layer had to stop before coverage (e.g. an arming refusal): the contract's
    fields, each robot's walk just its start, coverage incomplete."""
    starts = frame['starts']
    return {'map': {'file': frame['map'], 'width': frame['width'], 'height': frame['height'],
                    'free_cells': frame.get('free_cells', 0)},
            'algorithm': algorithm,
            'robots': [{'id': i, 'start': starts[i], 'path': [starts[i]]} for i in range(robots)],
            'metrics': {'max_length': 0, 'total_length': 0, 'std_length': 0.0, 'lower_bound': 0},
            'coverage': {'min_visits': 1, 'complete': False},
            'runtime_s': 0.0, 'ended_by': 'field_failure', 'failures': [reason]}
