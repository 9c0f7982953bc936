package ua.lab4.gles.engine.check

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.scene.Mode

/** The device check's verdict rule, its one JSON and its table text, on the plain JVM. */
class CheckJsonTest {
    private fun result(vararg verdicts: Verdict, error: String? = null) = DeviceCheckResult(
        DeviceInfo("Maker \"Q\"", "Model\\1\n", "Android 15 (API 35)", 1080, 2400, 2.5f, "R8G8B8A8 depth 24", 1500.0),
        GlInfo("V", "R", "OpenGL ES 3.2", "GLSL ES 3.20"),
        verdicts.mapIndexed { i, v -> CaseResult(CheckCase.entries[i], 300, if (v == Verdict.PASS) 1 else 9, 0.5, v) },
        listOf(FrameCost(Mode.DIFFUSE, 1080, 2400, 30, 3.456, Double.NaN)),
        warmUpMs = 12.345,
        checkMs = 4000.0,
        error = error
    )

    private val all = CheckCase.entries.size

    @Test
    fun `the verdict is ERROR when a case is missing or errs or the run stopped, FAIL when one fails, else PASS`() {
        assertEquals(Verdict.PASS, result(*Array(all) { Verdict.PASS }).verdict)
        assertEquals(Verdict.FAIL, result(*Array(all) { if (it == 3) Verdict.FAIL else Verdict.PASS }).verdict)
        assertEquals(Verdict.ERROR, result(*Array(all) { if (it == 3) Verdict.ERROR else Verdict.FAIL }).verdict)
        assertEquals(Verdict.ERROR, result(Verdict.PASS).verdict, "only one case judged")
        assertEquals(Verdict.ERROR, result(*Array(all) { Verdict.PASS }, error = "stopped").verdict)
    }

    @Test
    fun `the json escapes text, writes a non-finite number as null and keeps its keys in order`() {
        val json = result(*Array(all) { Verdict.PASS }).json()
        assertTrue("\"maker\": \"Maker \\\"Q\\\"\"" in json, json)
        assertTrue("\"model\": \"Model\\\\1\\n\"" in json, json)
        assertTrue("\"p95Ms\": null" in json && "\"medianMs\": 3.46" in json, json)
        assertTrue("\"warmUpMs\": 12.35" in json, json)
        val keys = Regex("^  \"(\\w+)\":", RegexOption.MULTILINE).findAll(json).map { it.groupValues[1] }.toList()
        assertEquals(
            listOf(
                "format", "verdict", "error", "device", "gl", "tolerance", "frame", "warmUpMs", "checkMs", "cases",
                "frameCosts"
            ),
            keys
        )
        assertEquals(json, result(*Array(all) { Verdict.PASS }).json(), "the same result, the same bytes")
    }

    @Test
    fun `the table starts with the verdict and has a row per case, its verdict first, in either language`() {
        val r = result(*Array(all) { if (it == 1) Verdict.FAIL else Verdict.PASS })
        val en = CheckTable.rows(r, CheckWords.ENGLISH)
        assertEquals("Device check: FAIL", en.first())
        assertEquals(CheckTable.text(r), en.joinToString("\n", postfix = "\n"), "./lab4 check prints the rows")
        assertTrue("FAIL  Specular: 300 points, max |Δ| 9/255, 50.0% within 2/255" in en, "$en")
        assertEquals(all, en.count { Regex("^(PASS|FAIL|ERROR)  ").containsMatchIn(it) }, "one row per case: $en")
        assertTrue("Diffuse: 3.46 / ?" in en && "Warm-up: 12 ms; check: 4000 ms" in en, "$en")
        val uk = CheckTable.rows(r, CheckWords.UKRAINIAN)
        assertEquals("Перевірка пристрою: FAIL", uk.first())
        assertTrue("PASS  Повершинно: точок 300, max |Δ| 1/255, у межах 2/255 — 50.0%" in uk, "$uk")
        assertTrue("Прогрів: 12 мс; перевірка: 4000 мс" in uk, "$uk")
        assertEquals(en.size, uk.size, "the same rows in both languages")
    }
}
