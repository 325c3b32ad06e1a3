# Operator command for an alert, received on /stability/ack (bridge -> predictor).
# Units: "[-]" = dimensionless, "[enum]" = one of the constants below.
uint8 COMMAND_ACKNOWLEDGE=1
uint8 COMMAND_SILENCE=2
uint8 COMMAND_TRANSFER=3
uint8 COMMAND_REQUEST_REPEAT=4

Header header              # [-] stamp: time the command was given
int32 alert_id             # [-] alert identifier the command refers to
int32 instance             # [-] alert instance the command refers to
uint8 command              # [enum] COMMAND_*
