# Driver InteractiveDriver: an operator's commands (motive run --live) shaped
# by rate limits and self-centring.
motive_plugin(motive_interactive_driver interactive_driver.cpp)
