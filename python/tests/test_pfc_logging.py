"""The logging rule documented in src/fmi2/logger.rs: logStatusError and logStatusFatal are
on from the start whatever loggingOn says and go off only when named in
fmi2SetDebugLogging; the other categories follow loggingOn; no names switches every
category; logAll names all; an unknown name is refused and changes nothing."""

import pytest

from pfc_testing.fmi import Slave, assert_refused, call_status
from pfc_testing.loop import closed_loop

CALLS = "logCalls"


def calls(s):
    return [m for m in s.log if m.category == CALLS]


def test_logging_off_sends_errors_but_no_calls(pfc):
    with Slave(pfc, logging_on=False) as s:
        s.init()
        closed_loop(s, 5)
        assert not s.log, s.log_text()
        errors = assert_refused(s, "fmi2ExitInitializationMode", s.s.exitInitializationMode)
        assert not calls(s)
        assert [m.category for m in errors] == ["logStatusError"]


def test_logging_on_sends_every_call(pfc):
    with Slave(pfc, logging_on=True) as s:
        s.init()
        closed_loop(s, 3)
        names = [m.message for m in calls(s)]
        for f in ("fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
                  "fmi2DoStep"):
            assert f in names, names
        assert names.count("fmi2DoStep") == 3


def test_calls_can_be_switched_on_and_off_by_name(pfc):
    with Slave(pfc, logging_on=False) as s:
        s.init()
        s.s.setDebugLogging(True, [CALLS])
        closed_loop(s, 2)
        assert [m.message for m in calls(s)].count("fmi2DoStep") == 2
        s.s.setDebugLogging(False, [CALLS])
        s.clear_log()
        closed_loop(s, 2, first=2)
        assert not s.log, s.log_text()


def test_errors_go_off_only_when_named(pfc):
    with Slave(pfc, logging_on=False) as s:
        s.init()
        s.s.setDebugLogging(False, ["logStatusError"])
        s.clear_log()
        assert call_status(s.s.cancelStep) == 3
        assert not s.log, "logStatusError was switched off by name"
        s.s.setDebugLogging(True, ["logStatusError"])
        assert_refused(s, "fmi2CancelStep", s.s.cancelStep)


def test_no_names_switches_every_category(pfc):
    with Slave(pfc, logging_on=False) as s:
        s.init()
        s.s.setDebugLogging(True, [])
        s.clear_log()
        assert call_status(s.s.cancelStep) == 3
        assert [m.category for m in s.log] == [CALLS, "logStatusError"], s.log_text()
        s.s.setDebugLogging(False, [])
        s.clear_log()
        assert call_status(s.s.cancelStep) == 3
        closed_loop(s, 2)
        assert not s.log, s.log_text()
        s.s.setDebugLogging(True, ["logAll"])
        s.clear_log()
        closed_loop(s, 1, first=2)
        assert calls(s)


def test_unknown_category_changes_nothing(pfc):
    with Slave(pfc, logging_on=False) as s:
        s.init()
        errors = assert_refused(s, "fmi2SetDebugLogging", s.s.setDebugLogging, True, [CALLS, "bogus"])
        assert any('"bogus"' in m.message for m in errors)
        s.clear_log()
        closed_loop(s, 2)
        assert not calls(s), "logCalls was switched on by a refused call"


def test_reset_restores_the_logging_of_instantiation(pfc):
    with Slave(pfc, logging_on=False) as s:
        s.s.setDebugLogging(True, [CALLS])
        s.s.reset()
        s.clear_log()
        s.init()
        assert not calls(s), s.log_text()


@pytest.mark.parametrize("logging_on", [False, True])
def test_error_messages_have_status_error_and_name_the_instance(pfc, logging_on):
    with Slave(pfc, name="my_controller", logging_on=logging_on) as s:
        s.init()
        assert_refused(s, "fmi2CancelStep", s.s.cancelStep)
        assert {m.instance for m in s.log} == {"my_controller"}
        for m in s.log:
            assert (m.status == 3) == (m.category == "logStatusError"), m


def test_a_long_message_is_not_cut_at_interior_characters(pfc):
    """The echoed category name is long and contains '%', quotes and non-ASCII."""
    name = "x" * 300 + "%n%s 'q' \u00e9"
    with Slave(pfc) as s:
        errors = assert_refused(s, "fmi2SetDebugLogging", s.s.setDebugLogging, True, [name])
        assert any(name in m.message for m in errors), s.log_text()
