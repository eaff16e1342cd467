//! `servodyn frame [FILE]`: everything one frame of the instrument draws (time, Bode, Nyquist,
//! root plane, figures) from the panel's whole design (see `servodyn::frame` for the format).

use servodyn::frame::FrameRequest;

/// `servodyn frame`: one frame request in, one frame out.
pub fn run(args: &[String]) -> Result<String, String> {
    super::json_command::run("frame", args, FrameRequest::run)
}
