package ua.lab4.gles.desktop.report

import java.io.File
import java.nio.file.Path
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertThrows
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.io.TempDir
import ua.lab4.gles.desktop.screens.ScreenSpec

/**
 * The probe figure's committed screens (docs/screens/report/workbench-1*.json, PhoneScreen.save: the lab's state
 * under "snapshot") give the probe back: its numbers and a tip for each of N, L, R, V inside the GL view. The
 * pyramid turns about y, so the probed point's height and the normal's y are the saved ones. A composed probe
 * screen without its probe stops the report with one line.
 */
class ProbeFigureTest {
    private val root = File("..").canonicalFile

    @Test
    fun `the committed probe screens hold the probe and the four arrows`() {
        for (name in listOf("workbench-1.json", "workbench-1-uk.json")) {
            val spec = ScreenSpec.read(File(root, "docs/screens/report/$name"))
            val read = ProbeLabels.read(spec)
            assertNotNull(read, "$name: no probe read from its snapshot")
            val (terms, tips) = read!!
            assertEquals(setOf(ProbeLabels.ORIGIN, "N", "L", "R", "V"), tips.keys, name)
            val (x, y, w, h) = spec.glRect
            for ((letter, tip) in tips) {
                assertTrue(tip.first in x.toFloat()..(x + w).toFloat(), "$name: $letter at $tip")
                assertTrue(tip.second in y.toFloat()..(y + h).toFloat(), "$name: $letter at $tip")
            }
            assertEquals(0.6146851, terms.point.y, 1e-5, "$name: the probed point's height")
            val n = doubleArrayOf(0.0, 0.6476484, 0.7619393)
            assertEquals(n[1] / Math.sqrt(n.sumOf { it * it }), terms.normal.y, 1e-5, "$name: the normal's y")
            assertTrue(terms.thetaDegrees in 0.0..90.0 && terms.distance > 0.0, "$name: θ and D")
        }
    }

    @Test
    fun `a composed probe screen without its probe fails loudly, in one line`(@TempDir dir: Path) {
        val json = File(dir.toFile(), "workbench-1.json")
        val committed = File(root, "docs/screens/report/workbench-1.json").readText()
        json.writeText(committed.replace("\"probing\": true", "\"probing\": false"))
        val e = assertThrows(FigureException::class.java) { ProbeLabels.required(ScreenSpec.read(json), json) }
        assertTrue(e.message!!.startsWith("$json: the probe figure's screen holds no probe"), e.message)
        assertFalse(e.message!!.contains('\n'))
    }
}
