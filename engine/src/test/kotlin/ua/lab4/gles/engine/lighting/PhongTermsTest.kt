package ua.lab4.gles.engine.lighting

import kotlin.math.acos
import kotlin.math.pow
import net.jqwik.api.ForAll
import net.jqwik.api.Property
import net.jqwik.api.constraints.FloatRange
import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.testing.SeparateFormulas

/** [LightingModel.evaluate] agrees with the cosines written out separately ([SeparateFormulas]) and F(D). */
class PhongTermsTest {
    @Property(tries = 300)
    fun `every quantity matches the separate formulas`(
        @ForAll @FloatRange(min = -3f, max = 3f) lx: Float,
        @ForAll @FloatRange(min = -1f, max = 4f) ly: Float,
        @ForAll @FloatRange(min = -3f, max = 3f) lz: Float,
        @ForAll @FloatRange(min = -4f, max = 4f) ex: Float,
        @ForAll @FloatRange(min = 0.5f, max = 6f) ey: Float,
        @ForAll @FloatRange(min = 0f, max = 1f) ka: Float,
        @ForAll @FloatRange(min = 0f, max = 1f) ks: Float,
        @ForAll @FloatRange(min = 1f, max = 1000f) p: Float,
        @ForAll @FloatRange(min = 0f, max = 2f) kq: Float
    ) {
        val lighting = Lighting(LightingVariant.FULL_PHONG_ATTENUATED, ka, 0.4f, ks, p, kq, Vector3f(1.5f, 1f, 0.5f))
        val point = Vector3d(0.3, 0.0, -0.2)
        val normal = Vector3d(0.0, 2.0, 0.0) // not unit: evaluate normalises
        val light = Vector3d(lx.toDouble(), ly.toDouble(), lz.toDouble())
        val eye = Vector3d(ex.toDouble(), ey.toDouble(), 2.0)
        val surface = Vector3f(0.9f, 0.5f, 0.2f)
        val t = LightingModel.evaluate(lighting, point, normal, light, eye, surface, PhongTerms())
        if (point.distance(light) < 1e-3) return
        assertEquals(SeparateFormulas.cosTheta(point, normal, light), t.cosTheta, 1e-12)
        assertEquals(SeparateFormulas.cosAlpha(point, normal, light, eye), t.cosAlpha, 1e-12)
        assertEquals(t.cosAlpha.pow(p.toDouble()), t.cosAlphaPowP, 1e-12)
        assertEquals(LightingModel.attenuation(point.distance(light), kq.toDouble()), t.attenuation, 1e-12)
        assertEquals(Math.toDegrees(acos(t.normal.dot(t.toLight).coerceIn(-1.0, 1.0))), t.thetaDegrees, 1e-9)
        val sum = Vector3d(t.ambient).add(t.diffuse).add(t.specular)
        assertEquals(0.0, sum.distance(t.color), 1e-12)
        assertEquals(t.color, LightingModel.shade(lighting, point, normal, light, eye, surface))
        // The reflected ray has the same angle to N as L: R·N = L·N, |R| = 1.
        assertEquals(t.toLight.dot(t.normal), t.reflected.dot(t.normal), 1e-9)
        assertEquals(1.0, t.reflected.length(), 1e-9)
    }

    @Test
    fun `a hand-worked point`() {
        // Light straight above at height 1, eye straight above at 2: cosθ = 1, R = N = V, cosα = 1, D = 1.
        val l = Lighting(LightingVariant.FULL_PHONG_ATTENUATED, 0.3f, 0.4f, 0.3f, 200f, 1f, Vector3f(2f))
        val t = LightingModel.evaluate(
            l,
            Vector3d(),
            Vector3d(0.0, 1.0, 0.0),
            Vector3d(0.0, 1.0, 0.0),
            Vector3d(0.0, 2.0, 0.0),
            Vector3f(0.5f),
            PhongTerms()
        )
        assertEquals(1.0, t.cosTheta, 1e-12)
        assertEquals(1.0, t.cosAlpha, 1e-12)
        assertEquals(0.5, t.attenuation, 1e-12) // 1 / (1 + 1·1²)
        assertEquals(0.5 * 0.3 * 1.0 * 0.5, t.ambient.x, 1e-7) // F·Ka·Ca·Cp
        assertEquals(0.5 * 0.4 * 1.0 * 2.0 * 0.5, t.diffuse.x, 1e-7) // F·Kd·cosθ·C·Cp
        assertEquals(0.5 * 0.3 * 1.0 * 2.0, t.specular.x, 1e-6) // F·Ks·cosᵖα·C
        assertEquals(0.0, t.thetaDegrees, 1e-6)
    }
}
