"""Suite-wide setup. A suite started in the background without job control (bash's `cmd &`)
inherits SIGINT ignored, and Python then leaves it ignored: the Ctrl-C tests (an interrupted run,
an interrupted campaign's subprocess) need it delivered, so the default handler is put back.
Children started by the tests then get SIGINT's default action again at exec."""
import signal

if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)
