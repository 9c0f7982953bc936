package ua.lab4.gles.engine.render

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test
import org.junit.jupiter.params.ParameterizedTest
import org.junit.jupiter.params.provider.CsvSource
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.testing.RecordingGl

/** The light point stays within the GL's GL_ALIASED_POINT_SIZE_RANGE, asked once per context, never in a frame. */
class PointSizeRangeTest {
    /** Keeps what goes to the marker program's uPointSize (location [POINT_SIZE]) and which pnames are asked. */
    private class PointSizeWatch(private val gl: RecordingGl) : Gl by gl {
        val pointSizes = mutableListOf<Float>()
        val asked = mutableListOf<Int>()

        override fun glUniform1f(location: Int, x: Float) {
            if (location == POINT_SIZE) pointSizes += x
            gl.glUniform1f(location, x)
        }

        override fun glGetFloatv(pname: Int, params: FloatArray, offset: Int) {
            asked += pname
            gl.glGetFloatv(pname, params, offset)
        }
    }

    private fun sentPointSize(requested: Float, vararg range: Float): Float {
        val recording = RecordingGl().apply {
            uniformLocation = { if (it == "uPointSize") POINT_SIZE else 1 }
            pointSizeRange = range
        }
        val gl = PointSizeWatch(recording)
        LightingRenderer(gl, lightPointPixels = requested).onSurfaceCreated()
        assertEquals(listOf(GlConstants.GL_ALIASED_POINT_SIZE_RANGE), gl.asked, "asked once, for the point range")
        assertEquals(LightingVariant.MAX_LIGHTS, gl.pointSizes.size, "one marker program per light")
        return gl.pointSizes.distinct().single()
    }

    @ParameterizedTest(name = "{0} px asked on a GL drawing {1}..{2} -> {3} px")
    @CsvSource(
        "30, 1, 1024, 30", // a 3x phone: as asked
        "15, 1, 1024, 15",
        "4, 1, 1024, 15", // never under the assignment's 15 where the GL allows it
        "2000, 1, 1024, 256", // the engine's own cap
        "30, 1, 8, 8", // a GL whose largest point is 8 px: its largest, not 15 (GL would clamp it anyway)
        "30, 1, 20, 20",
        "30, 0, 64, 30", // a min of 0 counts as 1
        "4, 20, 64, 20", // a GL whose smallest point is over 15
        "30, 0, 0, 30", // nonsense ranges: the old 15..256
        "300, NaN, NaN, 256",
        "30, 64, 8, 30",
        "4, 1, Infinity, 15",
        "NaN, 1, 8, 8" // a size that is not a number: 15, then the GL's range
    )
    fun `the point size sent is within the GL's range`(requested: Float, min: Float, max: Float, expected: Float) {
        assertEquals(expected, sentPointSize(requested, min, max))
    }

    @Test
    fun `the range is asked once per context and never in a steady frame`() {
        val recording = RecordingGl().apply { pointSizeRange = floatArrayOf(1f, 8f) }
        val renderer = LightingRenderer(recording, lightPointPixels = 30f)
        renderer.onSurfaceCreated()
        renderer.onSurfaceChanged(1080, 2400)
        assertEquals(1, recording.count("glGetFloatv"), "on build")
        for (mode in Mode.entries) {
            renderer.lab.select(mode)
            repeat(5) { renderer.drawFrame(it / 60f) }
        }
        assertEquals(1, recording.count("glGetFloatv"), "in frames")
        renderer.onSurfaceCreated() // a context loss: the new context is asked again
        assertEquals(2, recording.count("glGetFloatv"), "after a new surface")
    }

    private companion object {
        const val POINT_SIZE = 55
    }
}
