package ua.lab4.gles.engine.testing

import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants

/**
 * Wraps any [Gl] (a [RecordingGl] or a real backend) to play a driver whose draw calls fail: while [failingDraws],
 * glDrawArrays draws nothing and the next glGetError answers GL_INVALID_OPERATION, the way a real driver reports
 * it (so [ua.lab4.gles.engine.gl.CheckedGl] turns it into a GlException). [scissorOn] tracks GL_SCISSOR_TEST.
 */
public class FaultyGl(private val gl: Gl) : Gl by gl {
    /** While true, every glDrawArrays fails. */
    public var failingDraws: Boolean = false

    /** Whether GL_SCISSOR_TEST is enabled, as the calls through this wrapper left it. */
    public var scissorOn: Boolean = false
        private set

    private var pendingError = GlConstants.GL_NO_ERROR

    override fun glDrawArrays(mode: Int, first: Int, count: Int) {
        if (failingDraws) pendingError = GlConstants.GL_INVALID_OPERATION else gl.glDrawArrays(mode, first, count)
    }

    override fun glGetError(): Int {
        val error = gl.glGetError()
        if (error != GlConstants.GL_NO_ERROR) return error
        return pendingError.also { pendingError = GlConstants.GL_NO_ERROR }
    }

    override fun glEnable(cap: Int) {
        if (cap == GlConstants.GL_SCISSOR_TEST) scissorOn = true
        gl.glEnable(cap)
    }

    override fun glDisable(cap: Int) {
        if (cap == GlConstants.GL_SCISSOR_TEST) scissorOn = false
        gl.glDisable(cap)
    }
}
