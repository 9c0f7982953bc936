package ua.lab4.gles.engine.scene

import net.jqwik.api.ForAll
import net.jqwik.api.Property
import net.jqwik.api.constraints.IntRange
import net.jqwik.api.constraints.Size
import org.junit.jupiter.api.Assertions.assertTrue

/** Odd touch sequences with the probe switch flipping: never a crash, the probe on a surface or off, all finite. */
class ProbeTouchPropertyTest {
    @Property(tries = 200)
    fun `random touches, NaN and switch flips keep a bounded state`(
        @ForAll @Size(min = 1, max = 40) xs: List<Float>, // any float: huge, negative, on and off the view
        @ForAll @IntRange(min = 0, max = 3) mode: Int,
        @ForAll @IntRange(min = 0, max = 1000) seed: Int
    ) {
        val lab = LightingLab()
        lab.resize(1080, 2400)
        lab.select(Mode.entries[mode])
        val random = java.util.Random(seed.toLong())
        for ((i, x) in xs.withIndex()) {
            if (random.nextInt(7) == 0) lab.probing = !lab.probing
            val y = if (random.nextInt(9) == 0) Float.NaN else random.nextFloat() * 2600f - 100f
            lab.touch(x, y, random.nextInt(4), newGesture = random.nextInt(5) == 0)
            if (i % 5 == 0) lab.update(i / 10.0)
        }
        val scene = lab.scene
        assertTrue(scene.light.isFinite && scene.camera.eye.isFinite)
        if (scene.probe.active) {
            assertTrue(scene.probe.objectIndex in scene.objects.indices)
            assertTrue(scene.probe.worldPoint(scene).isFinite && scene.probe.worldNormal(scene).isFinite)
            val t = ua.lab4.gles.engine.lighting.PhongTerms()
            assertTrue(scene.probe.read(scene, t))
            assertTrue(t.color.isFinite && t.cosTheta in 0.0..1.0 && t.cosAlpha in 0.0..1.0)
        }
    }
}
