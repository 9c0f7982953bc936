package ua.lab4.gles.desktop.screens

import com.google.gson.JsonParser
import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertThrows
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.scene.LabSnapshotCodec

/**
 * [ScreenSpec] is the one reader of a phone screen's JSON: every committed docs/screens file (controls in the
 * layout of 2026-12-24) passes its checks with the values the composer used to take straight from the JSON, the
 * same file with its snapshot written today (controls by name) reads to the same state, and a bad value is one line.
 */
class ScreenSpecTest {
    private val screens = File("..").canonicalFile.resolve("docs/screens")

    private val committed = screens.walk().filter { it.name.endsWith(".json") }.sortedBy { it.path }.toList()

    @Test
    fun `every committed screen reads with the values the composer drew it with`() {
        assertTrue(committed.size >= 36, "${committed.size} JSONs in $screens")
        for (file in committed) {
            val spec = ScreenSpec.read(file)
            val json = JsonParser.parseString(file.readText()).asJsonObject
            assertEquals(json.get("mode").asString, spec.mode.name, "$file")
            assertEquals(json.getAsJsonArray("glRect").map { it.asInt }, spec.glRect, "$file")
            assertEquals(json.getAsJsonArray("covered").map { it.asFloat }, spec.covered, "$file")
            assertEquals(json.get("lightPointPixels").asFloat, spec.lightPointPixels, "$file")
            assertEquals(json.get("time").asFloat, spec.time.toFloat(), "$file")
            assertEquals(4, spec.snapshot.controls.values.filterNotNull().size, "$file: every mode's controls read")
        }
    }

    @Test
    fun `a committed screen with its snapshot written today reads to the same state`() {
        for (file in committed) {
            val text = file.readText()
            val old = ScreenSpec.read(file)
            val at = text.indexOf("\"snapshot\": ")
            val today = text.substring(0, at) + "\"snapshot\": " +
                LabSnapshotCodec.json(old.snapshot).replace("\n", "\n  ") + "\n}\n"
            assertTrue(today.contains("\"controls.${old.mode.name}.ka\": "), today)
            val spec = ScreenSpec.parse(today)
            assertEquals(old.snapshot.controls, spec.snapshot.controls, "$file")
            assertEquals(old.snapshot.mode, spec.snapshot.mode, "$file")
        }
    }

    @Test
    fun `a light point of no size the screen could hold is one line`() {
        val text = committed.first().readText()
        for (bad in listOf("-1.0", "1e9", "\"big\"")) {
            val e = assertThrows(ScreenSpec.Invalid::class.java) {
                ScreenSpec.parse(text.replace(Regex("\"lightPointPixels\": [^,]*"), "\"lightPointPixels\": $bad"))
            }
            assertNotNull(e.message)
            assertTrue(e.message!!.contains("lightPointPixels") && !e.message!!.contains('\n'), e.message)
        }
    }
}
