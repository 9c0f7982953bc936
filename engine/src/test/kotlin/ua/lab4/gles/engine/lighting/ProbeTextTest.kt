package ua.lab4.gles.engine.lighting

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test

/** The probe's numbers, formatted once for every front end. */
class ProbeTextTest {
    private val terms = PhongTerms().apply {
        thetaDegrees = 30.04
        alphaDegrees = 12.35
        cosTheta = 0.86602
        cosAlphaPowP = 0.0123
        distance = 2.345
        attenuation = 0.5
        ambient.set(0.1, 0.2, 0.3)
        diffuse.set(0.25, 0.5, 0.125)
        specular.set(0.0, 0.0, 1.5)
        color.set(0.35, 0.7, 1.925)
    }

    @Test
    fun `fields keep their precision and a decimal point`() {
        val f = ProbeText.fields(terms)
        assertEquals(listOf("30.0", "12.4", "0.866", "0.012", "2.35", "0.500"), f.geometry)
        assertEquals(
            listOf("(0.10, 0.20, 0.30)", "(0.25, 0.50, 0.13)", "(0.00, 0.00, 1.50)", "(0.35, 0.70, 1.93)"),
            listOf(f.ambient, f.diffuse, f.specular, f.color)
        )
        assertEquals(listOf(f.theta, f.alpha, f.cosTheta, f.cosAlphaPowP, f.distance, f.attenuation), f.geometry)
    }

    @Test
    fun `the report's Ukrainian gets the same digits with a decimal comma`() {
        val f = ProbeText.fields(terms, decimalComma = true)
        assertEquals(listOf("30,0", "12,4", "0,866", "0,012", "2,35", "0,500"), f.geometry)
        assertEquals("(0,35; 0,70; 1,93)", f.color)
    }

    @Test
    fun `the console line names every number`() {
        assertEquals(
            "θ 30.0°, α 12.4°, cosθ 0.866, cosᵖα 0.012, D 2.35, F(D) 0.500, ambient (0.10, 0.20, 0.30) + " +
                "diffuse (0.25, 0.50, 0.13) + specular (0.00, 0.00, 1.50) = (0.35, 0.70, 1.93)",
            ProbeText.line(terms)
        )
    }
}
