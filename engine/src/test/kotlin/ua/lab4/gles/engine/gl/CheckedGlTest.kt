package ua.lab4.gles.engine.gl

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows
import ua.lab4.gles.engine.testing.RecordingGl

class CheckedGlTest {
    @Test
    fun `an error after a call throws naming the call and the error`() {
        val raw = RecordingGl()
        val gl = CheckedGl(raw)
        gl.glDrawArrays(GlConstants.GL_TRIANGLES, 0, 3)
        raw.nextError = GlConstants.GL_INVALID_OPERATION
        val e = assertThrows<GlException> { gl.glDrawArrays(GlConstants.GL_TRIANGLES, 0, 3) }
        assertEquals("glDrawArrays failed: GL_INVALID_OPERATION (0x502)", e.message)
    }

    @Test
    fun `every call is checked`() {
        val raw = RecordingGl()
        val gl = CheckedGl(raw)
        gl.glEnable(GlConstants.GL_DEPTH_TEST)
        gl.glViewport(0, 0, 1, 1)
        gl.glUniform1f(1, 0f)
        assertEquals(3, raw.count("glGetError"))
    }
}
