"""The setting chart's table (:func:`sms_mj.sweep.decide.chart_table`): the texts a crew
reads beside the seat, written out here cell by cell."""
from sms_mj.sweep.decide import ChartRow, chart_table


def _row(kg, eq, pct, ok, bar=None):
    return ChartRow(occupant_kg=kg, equipment_kg=eq, setting_pct=pct, binding="R_modified", binding_value=0.5,
                    binding_limit=0.8, meets_all=ok, reason="", pressure_bar=bar)


def test_a_coil_seat_chart_has_no_pressure_column():
    labels, cells = chart_table([_row(60.0, None, 75.0, True), _row(90.0, 10.0, 100.0, False)])
    assert labels == ["occupant kg", "set the seat to", "all criteria met"]
    assert cells == [["60", "75 %", "yes"], ["90 + 10", "100 %", "no"]]


def test_a_gas_seat_chart_names_the_charge_pressure():
    labels, cells = chart_table([_row(75.5, 0.0, 87.5, True, 12.345), _row(100.0, None, 125.0, True)])
    assert labels == ["occupant kg", "set the seat to", "charge pressure", "all criteria met"]
    assert cells == [["75.5", "87.5 %", "12.35 bar", "yes"], ["100", "125 %", "–", "yes"]]
