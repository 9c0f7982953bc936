package ua.lab4.gles.engine.lighting

import kotlin.math.cos
import kotlin.math.sin
import kotlin.math.sqrt
import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test

/** Hand-computed values of the assignment's formulas. */
class LightingModelTest {
    private val origin = Vector3d(0.0, 0.0, 0.0)
    private val up = Vector3d(0.0, 1.0, 0.0)
    private val white = Vector3f(1f)

    /** The model's quantities at the origin (normal up) for a light at [light] and an eye at [eye]. */
    private fun at(light: Vector3d, eye: Vector3d = Vector3d(0.0, 5.0, 0.0)): PhongTerms =
        LightingModel.evaluate(Lighting.PYRAMID, origin, up, light, eye, white, PhongTerms())

    @Test
    fun `cos theta is 1 under the light and 0_5 at 60 degrees`() {
        assertEquals(1.0, at(Vector3d(0.0, 3.0, 0.0)).cosTheta, 1e-12)
        val sixty = Math.toRadians(60.0)
        assertEquals(0.5, at(Vector3d(sin(sixty), cos(sixty), 0.0)).cosTheta, 1e-12)
        assertEquals(0.0, at(Vector3d(0.0, -1.0, 0.0)).cosTheta, 0.0, "clamped at 0")
    }

    @Test
    fun `attenuation at distance 0, 1 and 2`() {
        assertEquals(1.0, LightingModel.attenuation(0.0, 1.0), 0.0)
        assertEquals(0.5, LightingModel.attenuation(1.0, 1.0), 1e-15)
        assertEquals(0.2, LightingModel.attenuation(2.0, 1.0), 1e-15)
    }

    @Test
    fun `specular is full in the mirror direction and falls off beside it`() {
        val light = Vector3d(-1.0, 1.0, 0.0)
        assertEquals(1.0, at(light, Vector3d(2.0, 2.0, 0.0)).cosAlpha, 1e-12)
        // Eye straight above: 45 degrees from the mirror ray.
        assertEquals(sqrt(0.5), at(light).cosAlpha, 1e-12)
        // Light behind the face: no highlight.
        assertEquals(0.0, at(Vector3d(-1.0, -1.0, 0.0), Vector3d(1.0, -1.0, 0.0)).cosAlpha, 0.0)
    }

    @Test
    fun `diffuse mode under the light at distance 1 is half of ka plus kd`() {
        val surface = Vector3f(1f, 0.5f, 0.25f)
        val c = LightingModel.shade(
            Lighting.DIFFUSE,
            origin,
            up,
            Vector3d(0.0, 1.0, 0.0),
            Vector3d(0.0, 5.0, 5.0),
            surface
        )
        // F(1) = 0.5; 0.5 * (0.3 + 0.7 * 1) * Cp
        assertEquals(0.5, c.x, 1e-6)
        assertEquals(0.25, c.y, 1e-6)
        assertEquals(0.125, c.z, 1e-6)
    }

    @Test
    fun `diffuse at 60 degrees and distance 2`() {
        val sixty = Math.toRadians(60.0)
        val light = Vector3d(2 * sin(sixty), 2 * cos(sixty), 0.0)
        val c = LightingModel.shade(Lighting.DIFFUSE, origin, up, light, Vector3d(0.0, 5.0, 0.0), white)
        assertEquals(0.2 * (0.3 + 0.7 * 0.5), c.x, 1e-6)
    }

    @Test
    fun `specular colour is the light's, not the surface's, and is not attenuated`() {
        val red = Vector3f(1f, 0f, 0f)
        val light = Vector3d(-10.0, 10.0, 0.0)
        val c = LightingModel.shade(Lighting.SPECULAR, origin, up, light, Vector3d(10.0, 10.0, 0.0), red)
        assertEquals(0.3 + 0.7, c.x, 1e-6)
        assertEquals(0.7, c.y, 1e-6, "green comes only from the white highlight")
        assertEquals(0.7, c.z, 1e-6)
    }

    @Test
    fun `full phong sums the three terms and attenuates them`() {
        val lighting = Lighting(LightingVariant.FULL_PHONG_ATTENUATED, 0.3f, 0.4f, 0.3f, 200f, attenuation = 1f)
        val light = Vector3d(-1.0, 1.0, 0.0) // D = sqrt 2, F = 1/3, cos theta = sqrt(0.5)
        val c = LightingModel.shade(lighting, origin, up, light, Vector3d(3.0, 3.0, 0.0), white)
        assertEquals((0.3 + 0.4 * sqrt(0.5) + 0.3) / 3.0, c.x, 1e-6)
    }

    @Test
    fun `bytes round and clamp like RGBA8`() {
        assertEquals(0, LightingModel.toByte(-0.5))
        assertEquals(128, LightingModel.toByte(0.5))
        assertEquals(255, LightingModel.toByte(3.0))
    }
}
