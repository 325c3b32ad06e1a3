# BAM-style (IMO MSC.302(87)) stability alert, published on /stability/warning on every change
# and cyclically. Units: SI; "[-]" = dimensionless, "[enum]" = one of the constants below,
# "[quantity]" = the SI unit of source_quantity (its name ends with the unit, e.g. heel_angle_rad).
uint8 PRIORITY_CAUTION=1
uint8 PRIORITY_WARNING=2
uint8 PRIORITY_ALARM=3
uint8 STATE_NORMAL=0
uint8 STATE_ACTIVE_UNACKNOWLEDGED=1
uint8 STATE_ACTIVE_ACKNOWLEDGED=2
uint8 STATE_RECTIFIED_UNACKNOWLEDGED=3
uint8 STATE_ACTIVE_SILENCED=4

Header header              # [-] stamp: model time of this alert revision
uint8 priority             # [enum] PRIORITY_*
uint8 state                # [enum] STATE_*
int32 alert_id             # [-] alert identifier (BAM alert id)
int32 instance             # [-] alert instance (e.g. the hold number + 1)
int32 revision             # [-] revision counter, incremented on every change of this alert
int32 escalation_count     # [-] times this alert has escalated while unacknowledged
string text                # [-] short human-readable alert text
string cause               # [-] why: which quantity, which threshold, how soon
float64 time_to_breach     # [s] forecast time until the threshold is crossed (0: now, inf: none)
string source_quantity     # [-] name of the quantity that triggered the alert, with unit suffix
float64 value              # [quantity] current (or forecast) value of source_quantity
float64 threshold          # [quantity] threshold of source_quantity that the rule uses
