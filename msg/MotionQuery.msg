# One semantic-attachment query: a ground action that starts, from a context.
string action                 # e.g. goto_region
string[] arguments            # e.g. [r, s, c3]
string[] trigger_functions    # the trigger atoms its at-start effects set, e.g. [triggered]
string[] trigger_arguments    # their arguments, space-separated, e.g. ["s c3"]
float64[] trigger_values      # their values, e.g. [1]
mptp/GeometricContext context
