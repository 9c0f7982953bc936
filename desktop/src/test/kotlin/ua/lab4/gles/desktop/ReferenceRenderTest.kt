package ua.lab4.gles.desktop

import org.junit.jupiter.params.ParameterizedTest
import org.junit.jupiter.params.provider.MethodSource
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.engine.scene.Mode

/**
 * Every pixel the shaders make, against the assignment's formulas evaluated on the CPU ([CpuReference]), leaving
 * out only pixels within 1 px of a silhouette or of the light point.
 * - highp (HIGHP define): at most [HIGHP_TOLERANCE]/255 per channel, everywhere.
 * - as shipped (mediump colours; llvmpipe computes mediump in real FP16, like a phone): see [MEDIUMP_TOLERANCE].
 */
class ReferenceRenderTest : HeadlessRenderTest(HeadlessRenderer(256, 512, highPrecision = true)) {
    fun frames() = REFERENCE_FRAMES.map { (mode, t) -> org.junit.jupiter.params.provider.Arguments.of(mode, t) }

    private fun check(renderer: HeadlessRenderer, mode: Mode, t: Float, tolerance: Int, tag: String) =
        assertMatchesReference(renderer, mode, t, tolerance, "reference $tag ${mode.name.lowercase()} t$t")

    @ParameterizedTest(name = "highp {0} t={1}")
    @MethodSource("frames")
    fun `highp matches the formulas within 2 of 255 on every pixel`(mode: Mode, t: Float) =
        check(r, mode, t, HIGHP_TOLERANCE, "highp")

    @ParameterizedTest(name = "mediump {0} t={1}")
    @MethodSource("frames")
    fun `mediump as shipped stays within the measured FP16 error`(mode: Mode, t: Float) {
        HeadlessRenderer(256, 512, highPrecision = false).use { check(it, mode, t, MEDIUMP_TOLERANCE, "mediump") }
    }

    companion object {
        const val HIGHP_TOLERANCE = 2

        /**
         * Shipped precision: mediump colours, highp geometry (phong.frag). Measured max error 1/255 in every mode
         * (printed by this test); 2 leaves one step for a driver's rounding. With geometry in mediump too the
         * measurement was 49/255 in the Specular highlight and 20/255 on the Pyramid: see the README.
         */
        const val MEDIUMP_TOLERANCE = 2
    }
}
