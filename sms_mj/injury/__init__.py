"""Injury and exposure metrics of seat-level acceleration (thesis chapter 3).

No MuJoCo here: everything works on a measured record alone.  Modules:
:mod:`.records` (reading, checking, resampling), :mod:`.sdof` (exact response of the
spine models), :mod:`.dri` (DRI, CDRR, IRC), :mod:`.weighting` (ISO 2631-1 weightings),
:mod:`.iso2631_1` (r.m.s., MTVV, VDV, EU exposure), :mod:`.iso2631_5` (2004, modified,
2018), :mod:`.shock` (peaks, TF, impact windows), :mod:`.report` (all of it as JSON).
"""
from sms_mj.injury.dri import combined_dynamic_response_ratio, dynamic_response_index, injury_risk_criterion
from sms_mj.injury.iso2631_5 import Exposure, iso2631_5_2004, iso2631_5_2018
from sms_mj.injury.records import SeatRecord, read_seat_record
from sms_mj.injury.report import seat_metrics

__all__ = ["Exposure", "SeatRecord", "combined_dynamic_response_ratio", "dynamic_response_index",
           "injury_risk_criterion", "iso2631_5_2004", "iso2631_5_2018", "read_seat_record", "seat_metrics"]
